#include "env/observations.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

using namespace mtac::env;

namespace {

struct Inputs {
  std::vector<double> q_rel = std::vector<double>(12, 0.1);
  std::vector<double> qd = std::vector<double>(12, 2.0);
  std::vector<float> last_action = std::vector<float>(12, -0.5f);
  ProprioceptiveInputs in;
  Inputs() {
    in.v_GB_B = {1.0, -0.5, 0.2};
    in.w_GB_B = {0.4, 0.0, -1.0};
    in.g_B = {0.0, 0.1, -0.99};
    in.command = {0.8, 0.0, 0.4, 0.0};
    in.joint_pos_minus_default_rad = q_rel;
    in.joint_vel_rad_per_s = qd;
    in.last_action = last_action;
  }
};

}  // namespace

TEST_CASE("The 48-value observation has legged_gym's layout and scales", "[env][observations]") {
  ObservationConfig config;
  config.noise.add_noise = false;
  Inputs x;
  std::vector<float> obs(ProprioceptiveSize(12));
  REQUIRE(obs.size() == 48);
  mtac::Rng rng(1);
  WriteProprioceptiveObservation(config, x.in, rng, obs);
  CHECK(obs[0] == Approx(2.0));  // v_x * 2
  CHECK(obs[1] == Approx(-1.0));
  CHECK(obs[3] == Approx(0.1));  // w_x * 0.25
  CHECK(obs[5] == Approx(-0.25));
  CHECK(obs[7] == Approx(0.1));    // gravity unscaled
  CHECK(obs[9] == Approx(1.6));    // command v_x * 2
  CHECK(obs[11] == Approx(0.1));   // command yaw rate * 0.25
  CHECK(obs[12] == Approx(0.1));   // joint position offset * 1
  CHECK(obs[24] == Approx(0.1));   // joint velocity * 0.05
  CHECK(obs[36] == Approx(-0.5));  // previous action unscaled
  CHECK(obs[47] == Approx(-0.5));
}

TEST_CASE("Observation noise is uniform within its bounds and absent on commands and actions",
          "[env][observations]") {
  ObservationConfig config;
  ObservationConfig clean = config;
  clean.noise.add_noise = false;
  Inputs x;
  std::vector<float> noisy(48), exact(48);
  mtac::Rng rng(3), unused(0);
  WriteProprioceptiveObservation(clean, x.in, unused, exact);
  // Bounds: lin_vel 0.1 * 2 = 0.2, ang_vel 0.2 * 0.25 = 0.05, gravity 0.05, dof_pos 0.01,
  // dof_vel 1.5 * 0.05 = 0.075, commands and actions 0.
  std::vector<double> bound(48, 0.0);
  for (int i = 0; i < 3; ++i) bound[i] = 0.2, bound[3 + i] = 0.05, bound[6 + i] = 0.05;
  for (int i = 0; i < 12; ++i) bound[12 + i] = 0.01, bound[24 + i] = 0.075;
  std::vector<double> max_dev(48, 0.0);
  for (int trial = 0; trial < 400; ++trial) {
    WriteProprioceptiveObservation(config, x.in, rng, noisy);
    for (int i = 0; i < 48; ++i) {
      const double dev = std::abs(noisy[i] - exact[i]);
      REQUIRE(dev <= bound[i] + 1e-6);
      max_dev[i] = std::max(max_dev[i], dev);
    }
  }
  for (int i = 0; i < 48; ++i) {
    INFO("index " << i);
    if (bound[i] > 0)
      CHECK(max_dev[i] > 0.8 * bound[i]);  // the noise really spans its range
    else
      CHECK(max_dev[i] == 0.0);
  }
}

TEST_CASE("Observations are clipped and heights follow clip(z - 0.5 - h, -1, 1) * 5",
          "[env][observations]") {
  ObservationConfig config;
  config.noise.add_noise = false;
  config.clip_observations = 1.5;
  Inputs x;
  std::vector<float> obs(48);
  mtac::Rng rng(1);
  WriteProprioceptiveObservation(config, x.in, rng, obs);
  CHECK(obs[0] == Approx(1.5));
  config.clip_observations = 100.0;
  const std::vector<double> ground = {0.0, 0.3, -2.0};
  std::vector<float> heights(3);
  WriteHeightObservation(config, 0.55, ground, rng, heights);
  CHECK(heights[0] == Approx(0.25));  // (0.55 - 0.5 - 0) * 5
  CHECK(heights[1] == Approx(-1.25));
  CHECK(heights[2] == Approx(5.0));  // clipped to 1 before scaling
}

TEST_CASE("Commands are drawn in range and small planar commands are zeroed", "[env][commands]") {
  CommandConfig c;
  c.heading_command = false;
  mtac::Rng rng(5);
  int zeroed = 0;
  for (int i = 0; i < 2000; ++i) {
    const Command cmd = SampleCommand(c, rng);
    REQUIRE(std::abs(cmd.lin_vel_x_mps) <= 1.0);
    REQUIRE(std::abs(cmd.ang_vel_yaw_rad_per_s) <= 1.0);
    const double n = std::hypot(cmd.lin_vel_x_mps, cmd.lin_vel_y_mps);
    REQUIRE((n == 0.0 || n > 0.2));
    zeroed += n == 0.0;
  }
  // P(|v| <= 0.2) for v uniform on [-1, 1]^2 is pi 0.04 / 4 = 3.1 %.
  CHECK(zeroed > 30);
  CHECK(zeroed < 100);
  CHECK(HeadingYawRate(1.0, 0.0, 0.5) == Approx(0.5));
  CHECK(HeadingYawRate(3.0, -3.0, 0.5) == Approx(0.5 * WrapToPi(6.0)));
  CHECK(HeadingYawRate(3.0, 0.0, 0.5) == 1.0);  // clipped
}

namespace {

// Stairs along x: 0.3 m treads (3 cells of 0.1 m) rising 0.1 m each, flat along y.
mtac::terrain::Heightfield StairField() {
  mtac::terrain::Heightfield f;
  f.nx = f.ny = 41;
  f.cell_size_m = 0.1;
  f.height_m.resize(41 * 41);
  for (int ix = 0; ix < 41; ++ix)
    for (int iy = 0; iy < 41; ++iy) f.at(ix, iy) = 0.1f * static_cast<float>(ix / 3);
  return f;
}

// The scan value of grid point (x, y) of the base frame (x outer, y inner).
double Scan(const ObservationConfig& c, const std::vector<double>& h, double x, double y) {
  const auto ix = std::find_if(c.measured_points_x_m.begin(), c.measured_points_x_m.end(),
                               [&](double v) { return std::abs(v - x) < 1e-9; });
  const auto iy = std::find_if(c.measured_points_y_m.begin(), c.measured_points_y_m.end(),
                               [&](double v) { return std::abs(v - y) < 1e-9; });
  REQUIRE(ix != c.measured_points_x_m.end());
  REQUIRE(iy != c.measured_points_y_m.end());
  return h[(ix - c.measured_points_x_m.begin()) * c.measured_points_y_m.size() +
           (iy - c.measured_points_y_m.begin())];
}

}  // namespace

TEST_CASE("The height scan reads legged_gym's samples on a stair tile, in the base's yaw frame",
          "[env][observations]") {
  ObservationConfig c;
  c.measure_heights = true;
  REQUIRE(c.num_height_points() == 187);
  const auto field = StairField();
  std::vector<double> h(187);
  const Eigen::Vector3d p(2.05, 2.05, 0.9);  // mid-cell: vertex (20, 20), height 0.6 m
  SECTION("heading along +x") {
    MeasureHeights(c, field, p, Eigen::Matrix3d::Identity(), h);
    CHECK(Scan(c, h, 0.0, 0.0) == Approx(0.6));   // min of vertices 20, 21 (0.6, 0.7), 20
    CHECK(Scan(c, h, 0.1, 0.0) == Approx(0.7));   // vertices 21, 22: both 0.7
    CHECK(Scan(c, h, -0.1, 0.0) == Approx(0.6));  // 19, 20
    // Vertices 23 (0.7) and 24 (0.8): the lower step, where the surface is 0.75 m.
    CHECK(Scan(c, h, 0.3, 0.0) == Approx(0.7));
    CHECK(Scan(c, h, 0.8, 0.5) == Approx(0.9));    // vertex 28 (x = 2.85, y = 2.55)
    CHECK(Scan(c, h, -0.8, -0.5) == Approx(0.4));  // vertex 12
    // The observation of the centre point: clip(0.9 - 0.5 - 0.6, -1, 1) * 5 = -1.
    std::vector<float> obs(187);
    c.noise.add_noise = false;
    mtac::Rng rng(1);
    WriteHeightObservation(c, p.z(), h, rng, obs);
    CHECK(obs[8 * 11 + 5] == Approx(-1.0));
  }
  SECTION("turned 90 degrees left, pitched and rolled: the grid turns with the heading only") {
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    MeasureHeights(c, field, p, R, h);
    CHECK(Scan(c, h, 0.3, 0.0) == Approx(0.6));   // ahead is +y: along the tread
    CHECK(Scan(c, h, 0.0, -0.3) == Approx(0.7));  // the right is +x: up the stairs
    CHECK(Scan(c, h, 0.0, 0.5) == Approx(0.5));   // the left is -x: world x 1.55, vertex 15
    CHECK(Scan(c, h, 0.8, -0.5) == Approx(0.8));  // world (2.55, 2.85): vertex 25
  }
  SECTION("outside the field the edge cells are read") {
    MeasureHeights(c, field, Eigen::Vector3d(-3.0, 2.05, 0.9), Eigen::Matrix3d::Identity(), h);
    for (double v : h) CHECK(v == Approx(0.0));
    MeasureHeights(c, field, Eigen::Vector3d(9.0, 2.05, 0.9), Eigen::Matrix3d::Identity(), h);
    for (double v : h) CHECK(v == Approx(1.3));  // min(vertex 39: 1.3, vertex 40: 1.3)
  }
}
