// legged_gym's actuator network (sim/actuator_network.h) against the TorchScript module's own
// outputs, its file errors, and the drive in the simulator (joint_drive.h).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "sim/actuator_network.h"
#include "sim/joint_drive.h"
#include "sim_test_util.h"

namespace mtac::sim {
namespace {

const std::string kNetworkFile = test::SourcePath("configs/robots/anydrive_v3_lstm.yaml");

struct Sample {
  double error_rad, vel_rad_per_s, torque_Nm;
};

// tests/data/actuator_network_reference.csv (scripts/export_actuator_network.py): per named
// sequence, the inputs and PyTorch's float32 torques, the state carried from a zero start.
std::map<std::string, std::vector<Sample>> ReadReference() {
  std::ifstream in(test::SourcePath("tests/data/actuator_network_reference.csv"));
  REQUIRE(in.good());
  std::map<std::string, std::vector<Sample>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("sequence,", 0) == 0) continue;
    std::stringstream row(line);
    std::string name, step, e, v, t;
    std::getline(row, name, ',');
    std::getline(row, step, ',');
    std::getline(row, e, ',');
    std::getline(row, v, ',');
    std::getline(row, t, ',');
    REQUIRE(std::stoi(step) == static_cast<int>(out[name].size()));
    out[name].push_back({std::stod(e), std::stod(v), std::stod(t)});
  }
  return out;
}

TEST_CASE("the actuator network reproduces the TorchScript module's torques", "[sim]") {
  const ActuatorNetwork net = ActuatorNetwork::Load(kNetworkFile);
  CHECK(net.source_sha256() == "21e596737788d7328f28513643e88775a62ef60bf31bdbd0b8fc796928bdb135");
  const auto reference = ReadReference();
  REQUIRE(reference.size() == 4);
  for (const auto& [name, samples] : reference) {
    INFO(name);
    REQUIRE(samples.size() == 400);
    std::vector<double> state(ActuatorNetwork::kStateSize, 0.0);
    double worst = 0.0, largest = 0.0;
    for (const Sample& s : samples) {
      double tau = 0.0;
      net.Step(1, &s.error_rad, &s.vel_rad_per_s, state.data(), &tau);
      worst = std::max(worst, std::abs(tau - s.torque_Nm));
      largest = std::max(largest, std::abs(s.torque_Nm));
    }
    // PyTorch runs in float32: its rounding, over 400 recurrent steps, against this double pass.
    CHECK(worst < 2e-4 * std::max(1.0, largest));
    CHECK(largest > 5.0);  // every sequence drives the joint
  }
}

// One joint's torque for one step.
double StepOne(const ActuatorNetwork& net, double error_rad, double vel,
               std::vector<double>& state) {
  double tau = 0.0;
  net.Step(1, &error_rad, &vel, state.data(), &tau);
  return tau;
}

TEST_CASE("the actuator network carries its state: the same input gives another torque", "[sim]") {
  const ActuatorNetwork net = ActuatorNetwork::Load(kNetworkFile);
  std::vector<double> state(ActuatorNetwork::kStateSize, 0.0);
  const double first = StepOne(net, 0.2, 0.0, state);
  double later = first;
  for (int k = 0; k < 20; ++k) later = StepOne(net, 0.2, 0.0, state);
  // From a zero state the drive answers 0.2 rad with about 9.6 N m, settling near 17 N m.
  CHECK(first == Approx(9.59).margin(0.01));
  CHECK(later == Approx(17.38).margin(0.01));
  std::vector<double> zero(ActuatorNetwork::kStateSize, 0.0);
  CHECK(StepOne(net, 0.2, 0.0, zero) == Approx(first).epsilon(1e-15));
}

TEST_CASE("the actuator network's joints are independent: 12 together equal 12 alone", "[sim]") {
  const ActuatorNetwork net = ActuatorNetwork::Load(kNetworkFile);
  const auto reference = ReadReference();
  const std::vector<Sample>& random = reference.at("random");
  constexpr int n = 12;
  std::vector<double> together(n * ActuatorNetwork::kStateSize, 0.0);
  std::vector<std::vector<double>> alone(n, std::vector<double>(ActuatorNetwork::kStateSize, 0.0));
  for (int k = 0; k < 100; ++k) {
    std::array<double, n> e, v, tau;
    for (int j = 0; j < n; ++j) {  // joint j replays the sequence shifted by 7 j steps
      e[j] = random[(k + 7 * j) % random.size()].error_rad;
      v[j] = random[(k + 7 * j) % random.size()].vel_rad_per_s;
    }
    net.Step(n, e.data(), v.data(), together.data(), tau.data());
    for (int j = 0; j < n; ++j)
      REQUIRE(tau[j] == Approx(StepOne(net, e[j], v[j], alone[j])).epsilon(1e-12));
  }
}

TEST_CASE("a bad actuator network file is named with its key", "[sim]") {
  const auto dir = std::filesystem::temp_directory_path() / "mtac_actuator_network_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "net.yaml").string();
  std::ifstream src(kNetworkFile);
  std::stringstream text;
  text << src.rdbuf();
  std::string yaml = text.str();
  SECTION("missing file") {
    CHECK_THROWS_WITH(ActuatorNetwork::Load((dir / "none.yaml").string()),
                      Catch::Contains("none.yaml: cannot read the actuator network file"));
  }
  SECTION("a row too short") {
    const auto at = yaml.find("weight_hh_l1:");
    const auto row = yaml.find("  - [", at);
    yaml.replace(row, yaml.find(',', row) + 1 - row, "  - [");
    std::ofstream(path) << yaml;
    CHECK_THROWS_WITH(ActuatorNetwork::Load(path),
                      Catch::Contains("net.yaml: weight_hh_l1: row 0: expected 8 values"));
  }
  SECTION("a missing key") {
    const auto at = yaml.find("out_scale:");
    yaml.erase(at, yaml.find('\n', at) + 1 - at);
    std::ofstream(path) << yaml;
    CHECK_THROWS_WITH(ActuatorNetwork::Load(path),
                      Catch::Contains("net.yaml: out_scale: expected a number"));
  }
  std::filesystem::remove_all(dir);
}

std::shared_ptr<const RobotModel> NetworkModel() {
  SimConfig config;
  config.actuator.model = "network";
  config.actuator.network_file = kNetworkFile;
  return test::AnymalModel(config);
}

TEST_CASE("with the actuator network the robot stands, and a reset zeroes the drives", "[sim]") {
  const auto model = NetworkModel();
  REQUIRE(model->actuator_network);
  const auto field = test::FlatField();
  RobotBatch batch(model, &field, 1, 1);
  InitialState s;
  s.p_GB_G = Vec3(0, 0, 0.56);
  batch.SetInitialState(0, s);
  REQUIRE(batch.data(0).actuator_state.size() == 12u * ActuatorNetwork::kStateSize);
  batch.StepPhysics(static_cast<int>(2.0 / model->config.dt_s));
  const RobotData& d = batch.data(0);
  const double weight = model->description.TotalMass() * model->config.gravity_mps2;
  CHECK(test::SumFootFz(d) == Approx(weight).epsilon(0.01));
  CHECK(p_GB_G(d).z() > 0.45);
  CHECK(v_GB_G(d).norm() < 1e-2);
  // Standing, the knees carry load: the applied torques are what the network gave.
  double knee_torque = 0.0;
  for (double t : d.joint_torque_Nm) knee_torque = std::max(knee_torque, std::abs(t));
  CHECK(knee_torque > 5.0);
  double norm = 0.0;
  for (double v : d.actuator_state) norm += v * v;
  CHECK(norm > 0.0);
  batch.Reset(0);
  for (double v : batch.data(0).actuator_state) CHECK(v == 0.0);
}

TEST_CASE("the drive law keeps the speed limit with either actuator", "[sim]") {
  const auto pd = test::AnymalModel();
  const auto net = NetworkModel();
  // Joint 0 pushed further past 20 rad/s: no torque; joint 1 braked from it: torque allowed;
  // joint 2 inside the limit: the PD law.
  std::vector<double> error(12, 0.0), rate(12, 0.0), tau(12), state;
  error[0] = 1.0, rate[0] = 25.0;
  error[1] = -1.0, rate[1] = 25.0;
  error[2] = 0.1, rate[2] = 1.0;
  DriveTorques(*pd, error.data(), rate.data(), state, tau.data());
  CHECK(tau[0] == 0.0);
  CHECK(tau[1] == Approx(-80.0));
  CHECK(tau[2] == Approx(80.0 * 0.1 - 2.0 * 1.0));
  state.assign(12 * ActuatorNetwork::kStateSize, 0.0);
  // The network brakes both over-speeding joints itself (its velocity input); a push along the
  // motion would be cut, so neither torque is positive.
  for (int k = 0; k < 10; ++k) {
    DriveTorques(*net, error.data(), rate.data(), state, tau.data());
    CHECK(tau[0] <= 0.0);
    CHECK(tau[1] <= 0.0);
  }
  CHECK(tau[1] < -10.0);
}

}  // namespace
}  // namespace mtac::sim
