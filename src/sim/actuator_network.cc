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

using Gates = Eigen::Array<double, ActuatorNetwork::kGates, Eigen::Dynamic, Eigen::ColMajor,
                           ActuatorNetwork::kGates, ActuatorNetwork::kMaxJoints>;
using Hidden = Eigen::Map<Eigen::Matrix<double, ActuatorNetwork::kHidden, Eigen::Dynamic>>;

// 1 / (1 + e^-x), vectorised (Eigen's packet exp).
template <class X>
auto Sigmoid(const X& x) {
  return (1.0 + (-x).exp()).inverse();
}

// One LSTM layer for all joints: gates (kGates x n) of pre-activations; h and c updated.
void Cell(const Gates& gates, Hidden& h, Hidden& c) {
  constexpr int n = ActuatorNetwork::kHidden;
  const auto i = Sigmoid(gates.topRows<n>());
  const auto f = Sigmoid(gates.middleRows<n>(n));
  const auto g = 2.0 * Sigmoid(2.0 * gates.middleRows<n>(2 * n)) - 1.0;  // tanh
  const auto o = Sigmoid(gates.bottomRows<n>());
  c.array() = f * c.array() + i * g;
  h.array() = o * (2.0 * Sigmoid(2.0 * c.array()) - 1.0);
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
  net.in_scale_ = ReadMatrix(root, path, "in_scale", 1, 2).transpose();
  net.out_scale_ = ReadScalar(root, path, "out_scale");
  net.w_ih_1_ = ReadMatrix(root, path, "weight_ih_l0", kGates, 2);
  net.w_hh_1_ = ReadMatrix(root, path, "weight_hh_l0", kGates, kHidden);
  net.w_ih_2_ = ReadMatrix(root, path, "weight_ih_l1", kGates, kHidden);
  net.w_hh_2_ = ReadMatrix(root, path, "weight_hh_l1", kGates, kHidden);
  net.b_1_ = (ReadMatrix(root, path, "bias_ih_l0", 1, kGates) +
              ReadMatrix(root, path, "bias_hh_l0", 1, kGates))
                 .transpose();
  net.b_2_ = (ReadMatrix(root, path, "bias_ih_l1", 1, kGates) +
              ReadMatrix(root, path, "bias_hh_l1", 1, kGates))
                 .transpose();
  net.w_out_ = ReadMatrix(root, path, "linear_weight", 1, kHidden);
  net.b_out_ = ReadMatrix(root, path, "linear_bias", 1, 1)(0, 0);
  if (const YAML::Node sha = root["source_sha256"]; sha && sha.IsScalar())
    net.source_sha256_ = sha.as<std::string>();
  return net;
}

void ActuatorNetwork::Step(int n, const double* position_error_rad,
                           const double* joint_vel_rad_per_s, double* state,
                           double* torque_Nm) const {
  Hidden h1(state, kHidden, n), c1(state + kHidden * n, kHidden, n);
  Hidden h2(state + 2 * kHidden * n, kHidden, n), c2(state + 3 * kHidden * n, kHidden, n);
  Eigen::Matrix<double, 2, Eigen::Dynamic, Eigen::ColMajor, 2, kMaxJoints> x(2, n);
  for (int j = 0; j < n; ++j)
    x.col(j) << in_scale_[0] * position_error_rad[j], in_scale_[1] * joint_vel_rad_per_s[j];
  Gates gates(kGates, n);
  // Coefficient-based products: no GEMM packing for these small sizes.
  gates.matrix().noalias() = w_ih_1_.lazyProduct(x);
  gates.matrix().noalias() += w_hh_1_.lazyProduct(h1);
  gates.colwise() += b_1_.array();
  Cell(gates, h1, c1);
  gates.matrix().noalias() = w_ih_2_.lazyProduct(h1);
  gates.matrix().noalias() += w_hh_2_.lazyProduct(h2);
  gates.colwise() += b_2_.array();
  Cell(gates, h2, c2);
  for (int j = 0; j < n; ++j)
    torque_Nm[j] = out_scale_ * (w_out_.transpose().dot(h2.col(j)) + b_out_);
}

}  // namespace mtac::sim
