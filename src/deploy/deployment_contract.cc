#include "deploy/deployment_contract.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "core/version.h"

namespace mtac::deploy {
namespace {

// The shortest of %.15g, %.16g and %.17g that reads back as the same double.
std::string Number(double v) {
  char text[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> parts;
  if (text.empty()) return parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  return parts;
}

// Reads the entries back by key, with errors naming the source and the key.
class Lookup {
 public:
  Lookup(const KeyValues& values, const std::string& source) : values_(values), source_(source) {}
  const std::string& Text(const std::string& key) const {
    for (const auto& e : values_)
      if (e.key == key) return e.value;
    throw Error(source_ + ": metadata key " + key + " missing");
  }
  double Real(const std::string& key) const { return ParseReal(key, Text(key)); }
  int64_t Integer(const std::string& key) const {
    const double v = Real(key);
    ThrowUnless(v == static_cast<double>(static_cast<int64_t>(v)),
                source_ + ": metadata key " + key + ": expected an integer, got " + Text(key));
    return static_cast<int64_t>(v);
  }
  std::vector<double> Reals(const std::string& key) const {
    std::vector<double> out;
    for (const auto& part : Split(Text(key))) out.push_back(ParseReal(key, part));
    return out;
  }
  std::vector<std::string> Names(const std::string& key) const { return Split(Text(key)); }

 private:
  double ParseReal(const std::string& key, const std::string& text) const {
    size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    ThrowUnless(used == text.size() && used > 0,
                source_ + ": metadata key " + key + ": expected a number, got '" + text + "'");
    return v;
  }
  const KeyValues& values_;
  std::string source_;
};

}  // namespace

std::string JoinNumbers(const std::vector<double>& values) {
  std::string out;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) out += ',';
    out += Number(values[i]);
  }
  return out;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i) out += ',';
    out += names[i];
  }
  return out;
}

DeploymentContract MakeContract(const policy::TrainExpertConfig& config, int observation_size,
                                int action_size, const std::string& fingerprint,
                                int64_t iteration) {
  const sim::SimConfig& sim = config.sim;
  const env::ObservationConfig& obs = config.env.observations;
  const int n = static_cast<int>(sim.joint_names.size());
  ThrowUnless(action_size == n, "export: the policy has " + std::to_string(action_size) +
                                    " actions but its robot config " + std::to_string(n) +
                                    " joints");
  DeploymentContract c;
  c.policy_name = config.name;
  c.policy_fingerprint = fingerprint;
  c.policy_iteration = iteration;
  c.mtac_version = version_info::kMtacVersion;
  c.observation_size = observation_size;
  c.action_size = action_size;
  c.joint_names = sim.joint_names;
  c.default_joint_pos_rad = sim.default_joint_pos_rad;
  c.joint_stiffness_Nm_per_rad.assign(n, sim.kp_Nm_per_rad);
  c.joint_damping_Nms_per_rad.assign(n, sim.kd_Nms_per_rad);
  c.torque_limit_Nm = sim.torque_limit_Nm;
  c.joint_speed_limit_rad_per_s = sim.joint_speed_limit_rad_per_s;
  c.action_scale = sim.action_scale;
  c.action_clip = config.env.clip_actions;
  // env/observations.h: the proprioceptive layout, then the height samples.
  const env::ObservationScales& s = obs.scales;
  c.observation_terms = {{"base_lin_vel", 3},
                         {"base_ang_vel", 3},
                         {"projected_gravity", 3},
                         {"velocity_commands", 3},
                         {"joint_pos", n},
                         {"joint_vel", n},
                         {"actions", n}};
  auto& scale = c.observation_scale;
  scale.insert(scale.end(), 3, s.lin_vel);
  scale.insert(scale.end(), 3, s.ang_vel);
  scale.insert(scale.end(), 3, 1.0);
  scale.insert(scale.end(), {s.lin_vel, s.lin_vel, s.ang_vel});
  scale.insert(scale.end(), n, s.dof_pos);
  scale.insert(scale.end(), n, s.dof_vel);
  scale.insert(scale.end(), n, 1.0);
  if (obs.measure_heights) {
    c.observation_terms.push_back({"height_scan", obs.num_height_points()});
    scale.insert(scale.end(), obs.num_height_points(), s.height_measurements);
    c.height_points_x_m = obs.measured_points_x_m;
    c.height_points_y_m = obs.measured_points_y_m;
  }
  ThrowUnless(static_cast<int>(scale.size()) == observation_size,
              "export: the policy reads " + std::to_string(observation_size) +
                  " observation values but its config describes " + std::to_string(scale.size()));
  c.observation_clip = obs.clip_observations;
  c.command_scale = {s.lin_vel, s.lin_vel, s.ang_vel};
  c.physics_dt_s = sim.dt_s;
  c.decimation = sim.decimation;
  c.control_period_s = sim.dt_s * sim.decimation;
  return c;
}

KeyValues ToKeyValues(const DeploymentContract& c) {
  std::vector<std::string> term_names;
  std::vector<double> term_sizes;
  for (const auto& t : c.observation_terms)
    term_names.push_back(t.name), term_sizes.push_back(t.size);
  KeyValues kv = {
      {"mtac_contract_version", std::to_string(kContractVersion)},
      {"policy_name", c.policy_name},
      {"policy_kind", c.policy_kind},
      {"policy_fingerprint", c.policy_fingerprint},
      {"policy_iteration", std::to_string(c.policy_iteration)},
      {"mtac_version", c.mtac_version},
      {"input_name", c.input_name},
      {"output_name", c.output_name},
      {"observation_size", std::to_string(c.observation_size)},
      {"action_size", std::to_string(c.action_size)},
      {"joint_names", JoinNames(c.joint_names), true},
      {"default_joint_pos_rad", JoinNumbers(c.default_joint_pos_rad), true},
      {"joint_stiffness_Nm_per_rad", JoinNumbers(c.joint_stiffness_Nm_per_rad), true},
      {"joint_damping_Nms_per_rad", JoinNumbers(c.joint_damping_Nms_per_rad), true},
      {"torque_limit_Nm", Number(c.torque_limit_Nm)},
      {"joint_speed_limit_rad_per_s", Number(c.joint_speed_limit_rad_per_s)},
      {"action_scale", Number(c.action_scale)},
      {"action_clip", Number(c.action_clip)},
      {"observation_names", JoinNames(term_names), true},
      {"observation_sizes", JoinNumbers(term_sizes), true},
      {"observation_scale", JoinNumbers(c.observation_scale), true},
      {"observation_clip", Number(c.observation_clip)},
      {"command_names", JoinNames(c.command_names), true},
      {"command_scale", JoinNumbers(c.command_scale), true},
      {"control_period_s", Number(c.control_period_s)},
      {"physics_dt_s", Number(c.physics_dt_s)},
      {"decimation", std::to_string(c.decimation)},
  };
  if (!c.height_points_x_m.empty()) {
    kv.push_back({"height_points_x_m", JoinNumbers(c.height_points_x_m), true});
    kv.push_back({"height_points_y_m", JoinNumbers(c.height_points_y_m), true});
    kv.push_back({"height_base_offset_m", Number(c.height_base_offset_m)});
    kv.push_back({"height_clip_m", Number(c.height_clip_m)});
  }
  return kv;
}

DeploymentContract FromKeyValues(const KeyValues& values, const std::string& source) {
  const Lookup k(values, source);
  ThrowUnless(k.Integer("mtac_contract_version") == kContractVersion,
              source + ": metadata key mtac_contract_version: expected " +
                  std::to_string(kContractVersion) + ", got " + k.Text("mtac_contract_version"));
  DeploymentContract c;
  c.policy_name = k.Text("policy_name");
  c.policy_kind = k.Text("policy_kind");
  c.policy_fingerprint = k.Text("policy_fingerprint");
  c.policy_iteration = k.Integer("policy_iteration");
  c.mtac_version = k.Text("mtac_version");
  c.input_name = k.Text("input_name");
  c.output_name = k.Text("output_name");
  c.observation_size = static_cast<int>(k.Integer("observation_size"));
  c.action_size = static_cast<int>(k.Integer("action_size"));
  c.joint_names = k.Names("joint_names");
  c.default_joint_pos_rad = k.Reals("default_joint_pos_rad");
  c.joint_stiffness_Nm_per_rad = k.Reals("joint_stiffness_Nm_per_rad");
  c.joint_damping_Nms_per_rad = k.Reals("joint_damping_Nms_per_rad");
  c.torque_limit_Nm = k.Real("torque_limit_Nm");
  c.joint_speed_limit_rad_per_s = k.Real("joint_speed_limit_rad_per_s");
  c.action_scale = k.Real("action_scale");
  c.action_clip = k.Real("action_clip");
  const auto names = k.Names("observation_names");
  const auto sizes = k.Reals("observation_sizes");
  ThrowUnless(names.size() == sizes.size(),
              source + ": metadata keys observation_names and observation_sizes differ in length");
  for (size_t i = 0; i < names.size(); ++i)
    c.observation_terms.push_back({names[i], static_cast<int>(sizes[i])});
  c.observation_scale = k.Reals("observation_scale");
  c.observation_clip = k.Real("observation_clip");
  c.command_names = k.Names("command_names");
  c.command_scale = k.Reals("command_scale");
  c.control_period_s = k.Real("control_period_s");
  c.physics_dt_s = k.Real("physics_dt_s");
  c.decimation = static_cast<int>(k.Integer("decimation"));
  for (const auto& t : c.observation_terms)
    if (t.name == "height_scan") {
      c.height_points_x_m = k.Reals("height_points_x_m");
      c.height_points_y_m = k.Reals("height_points_y_m");
      c.height_base_offset_m = k.Real("height_base_offset_m");
      c.height_clip_m = k.Real("height_clip_m");
    }
  return c;
}

std::string KeyValuesToYaml(const KeyValues& values, const std::string& comment) {
  YAML::Emitter out;
  out << YAML::Comment(comment) << YAML::Newline << YAML::BeginMap;
  for (const auto& e : values) {
    out << YAML::Key << e.key << YAML::Value;
    if (e.list) {
      out << YAML::Flow << YAML::BeginSeq;
      for (const auto& part : Split(e.value)) out << part;
      out << YAML::EndSeq;
    } else {
      out << e.value;
    }
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace mtac::deploy
