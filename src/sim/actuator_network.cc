#include "sim/actuator_network.h"

#include <cmath>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "core/error.h"

namespace mtac::sim {
namespace {

// The matrix `key` of `rows` x `cols` (a list of rows; a vector when rows is 1 and the value is a
// flat list).
Eigen::MatrixXd ReadMatrix(const YAML::Node& root, const std::string& path, const std::string& key,
                           int rows, int cols) {
  const YAML::Node node = root[key];
  const std::string where = path + ": " + key + ": ";
  if (!node || !node.IsSequence())
    throw Error(where + "expected a list of " + std::to_string(rows) + " x " +
                std::to_string(cols) + " numbers");
  Eigen::MatrixXd m(rows, cols);
  const bool flat = rows == 1 && node.size() > 0 && node[0].IsScalar();
  if (flat ? static_cast<int>(node.size()) != cols : static_cast<int>(node.size()) != rows)
    throw Error(where + "expected " + std::to_string(flat ? cols : rows) + " " +
                (flat ? "values" : "rows") + ", got " + std::to_string(node.size()));
  for (int r = 0; r < rows; ++r) {
    const YAML::Node row = flat ? node : node[r];
    if (!row.IsSequence() || static_cast<int>(row.size()) != cols)
      throw Error(where + "row " + std::to_string(r) + ": expected " + std::to_string(cols) +
                  " values");
    for (int c = 0; c < cols; ++c) {
      try {
        m(r, c) = row[c].as<double>();
      } catch (const YAML::Exception&) {
        throw Error(where + "row " + std::to_string(r) + ": expected numbers, got '" +
                    row[c].as<std::string>("?") + "'");
      }
      if (!std::isfinite(m(r, c))) throw Error(where + "expected finite values");
    }
  }
  return m;
}

double ReadScalar(const YAML::Node& root, const std::string& path, const std::string& key) {
  const YAML::Node node = root[key];
  double v = 0.0;
  try {
    if (!node || !node.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    throw Error(path + ": " + key + ": expected a number");
  }
  if (!std::isfinite(v)) throw Error(path + ": " + key + ": expected a finite number");
  return v;
}

template <size_t kRows, size_t kCols>
void Assign(const Eigen::MatrixXd& m, std::array<std::array<double, kCols>, kRows>& out) {
  for (size_t r = 0; r < kRows; ++r)
    for (size_t c = 0; c < kCols; ++c) out[r][c] = m(r, c);
}

template <size_t kCols>
void AssignRow(const Eigen::MatrixXd& m, std::array<double, kCols>& out) {
  for (size_t c = 0; c < kCols; ++c) out[c] = m(0, c);
}

// gates += W x, W with kIn inputs per row.
template <size_t kIn>
void AddProduct(const std::array<std::array<double, kIn>, ActuatorNetwork::kGates>& w,
                const double* x, double* gates) {
  for (int r = 0; r < ActuatorNetwork::kGates; ++r) {
    double sum = 0.0;
    for (size_t c = 0; c < kIn; ++c) sum += w[r][c] * x[c];
    gates[r] += sum;
  }
}

inline double Sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

// One LSTM cell: gates = pre-activations (kGates), h and c updated in place.
void Cell(const double* gates, double* h, double* c) {
  constexpr int n = ActuatorNetwork::kHidden;
  for (int k = 0; k < n; ++k) {
    const double i = Sigmoid(gates[k]);
    const double f = Sigmoid(gates[n + k]);
    const double g = std::tanh(gates[2 * n + k]);
    const double o = Sigmoid(gates[3 * n + k]);
    c[k] = f * c[k] + i * g;
    h[k] = o * std::tanh(c[k]);
  }
}

}  // namespace

ActuatorNetwork ActuatorNetwork::Load(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw Error(path + ": cannot read the actuator network file (sim.actuator.network_file)");
  } catch (const YAML::Exception& e) {
    throw Error(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw Error(path + ": expected a map of the actuator network's weights");
  if (ReadScalar(root, path, "hidden_size") != kHidden)
    throw Error(path + ": hidden_size: expected " + std::to_string(kHidden));
  if (ReadScalar(root, path, "num_layers") != 2) throw Error(path + ": num_layers: expected 2");
  ActuatorNetwork net;
  AssignRow(ReadMatrix(root, path, "in_scale", 1, 2), net.in_scale_);
  net.out_scale_ = ReadScalar(root, path, "out_scale");
  Assign(ReadMatrix(root, path, "weight_ih_l0", kGates, 2), net.w_ih_1_);
  Assign(ReadMatrix(root, path, "weight_hh_l0", kGates, kHidden), net.w_hh_1_);
  Assign(ReadMatrix(root, path, "weight_ih_l1", kGates, kHidden), net.w_ih_2_);
  Assign(ReadMatrix(root, path, "weight_hh_l1", kGates, kHidden), net.w_hh_2_);
  AssignRow(ReadMatrix(root, path, "bias_ih_l0", 1, kGates) +
                ReadMatrix(root, path, "bias_hh_l0", 1, kGates),
            net.b_1_);
  AssignRow(ReadMatrix(root, path, "bias_ih_l1", 1, kGates) +
                ReadMatrix(root, path, "bias_hh_l1", 1, kGates),
            net.b_2_);
  AssignRow(ReadMatrix(root, path, "linear_weight", 1, kHidden), net.w_out_);
  net.b_out_ = ReadMatrix(root, path, "linear_bias", 1, 1)(0, 0);
  if (const YAML::Node sha = root["source_sha256"]; sha && sha.IsScalar())
    net.source_sha256_ = sha.as<std::string>();
  return net;
}

double ActuatorNetwork::Step(double position_error_rad, double joint_vel_rad_per_s,
                             double* state) const {
  double* h1 = state;
  double* c1 = state + kHidden;
  double* h2 = state + 2 * kHidden;
  double* c2 = state + 3 * kHidden;
  const double x[2] = {in_scale_[0] * position_error_rad, in_scale_[1] * joint_vel_rad_per_s};
  std::array<double, kGates> gates = b_1_;
  AddProduct(w_ih_1_, x, gates.data());
  AddProduct(w_hh_1_, h1, gates.data());
  Cell(gates.data(), h1, c1);
  gates = b_2_;
  AddProduct(w_ih_2_, h1, gates.data());
  AddProduct(w_hh_2_, h2, gates.data());
  Cell(gates.data(), h2, c2);
  double out = b_out_;
  for (int k = 0; k < kHidden; ++k) out += w_out_[k] * h2[k];
  return out_scale_ * out;
}

}  // namespace mtac::sim
