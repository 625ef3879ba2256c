#include "deploy/deployment_contract.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "core/version.h"
#include "sim/actuator_network.h"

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
  const std::string& source() const { return source_; }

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
  c.actuator_model = sim.actuator.model;
  if (sim.actuator.model == "network")
    c.actuator_network_sha256 =
        sim::ActuatorNetwork::Load(sim.actuator.network_file).source_sha256();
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

namespace {

// The contract's keys, in metadata order, each once: ToKeyValues writes them and FromKeyValues
// reads them through the same list. The observation terms are two keys (names, sizes); the
// height-scan keys exist only for a policy with a height_scan term.
template <class C, class V>
void VisitContract(C& c, V& v) {
  v("policy_name", c.policy_name);
  v("policy_kind", c.policy_kind);
  v("policy_fingerprint", c.policy_fingerprint);
  v("policy_iteration", c.policy_iteration);
  v("mtac_version", c.mtac_version);
  v("input_name", c.input_name);
  v("output_name", c.output_name);
  v("observation_size", c.observation_size);
  v("action_size", c.action_size);
  v("joint_names", c.joint_names);
  v("default_joint_pos_rad", c.default_joint_pos_rad);
  v("joint_stiffness_Nm_per_rad", c.joint_stiffness_Nm_per_rad);
  v("joint_damping_Nms_per_rad", c.joint_damping_Nms_per_rad);
  v("torque_limit_Nm", c.torque_limit_Nm);
  v("joint_speed_limit_rad_per_s", c.joint_speed_limit_rad_per_s);
  v("actuator_model", c.actuator_model);
  v("actuator_network_sha256", c.actuator_network_sha256);
  v("action_scale", c.action_scale);
  v("action_clip", c.action_clip);
  v.Terms("observation_names", "observation_sizes", c.observation_terms);
  v("observation_scale", c.observation_scale);
  v("observation_clip", c.observation_clip);
  v("command_names", c.command_names);
  v("command_scale", c.command_scale);
  v("control_period_s", c.control_period_s);
  v("physics_dt_s", c.physics_dt_s);
  v("decimation", c.decimation);
  bool heights = false;
  for (const auto& t : c.observation_terms) heights |= t.name == "height_scan";
  if (!heights) return;
  v("height_points_x_m", c.height_points_x_m);
  v("height_points_y_m", c.height_points_y_m);
  v("height_base_offset_m", c.height_base_offset_m);
  v("height_clip_m", c.height_clip_m);
  v("height_sampling", c.height_sampling);
}

struct Writer {
  KeyValues kv;
  void operator()(const char* key, const std::string& v) { kv.push_back({key, v}); }
  void operator()(const char* key, int64_t v) { kv.push_back({key, std::to_string(v)}); }
  void operator()(const char* key, int v) { kv.push_back({key, std::to_string(v)}); }
  void operator()(const char* key, double v) { kv.push_back({key, Number(v)}); }
  void operator()(const char* key, const std::vector<double>& v) {
    kv.push_back({key, JoinNumbers(v), true});
  }
  void operator()(const char* key, const std::vector<std::string>& v) {
    kv.push_back({key, JoinNames(v), true});
  }
  void Terms(const char* names_key, const char* sizes_key,
             const std::vector<ObservationTerm>& terms) {
    std::vector<std::string> names;
    std::vector<double> sizes;
    for (const auto& t : terms) names.push_back(t.name), sizes.push_back(t.size);
    (*this)(names_key, names);
    (*this)(sizes_key, sizes);
  }
};

struct Reader {
  const Lookup& k;
  void operator()(const char* key, std::string& v) { v = k.Text(key); }
  void operator()(const char* key, int64_t& v) { v = k.Integer(key); }
  void operator()(const char* key, int& v) { v = static_cast<int>(k.Integer(key)); }
  void operator()(const char* key, double& v) { v = k.Real(key); }
  void operator()(const char* key, std::vector<double>& v) { v = k.Reals(key); }
  void operator()(const char* key, std::vector<std::string>& v) { v = k.Names(key); }
  void Terms(const char* names_key, const char* sizes_key, std::vector<ObservationTerm>& terms) {
    const auto names = k.Names(names_key);
    const auto sizes = k.Reals(sizes_key);
    ThrowUnless(names.size() == sizes.size(), k.source() + ": metadata keys " + names_key +
                                                  " and " + sizes_key + " differ in length");
    terms.clear();
    for (size_t i = 0; i < names.size(); ++i)
      terms.push_back({names[i], static_cast<int>(sizes[i])});
  }
};

}  // namespace

KeyValues ToKeyValues(const DeploymentContract& c) {
  Writer w;
  w.kv.push_back({"mtac_contract_version", std::to_string(kContractVersion)});
  VisitContract(c, w);
  return w.kv;
}

DeploymentContract FromKeyValues(const KeyValues& values, const std::string& source) {
  const Lookup k(values, source);
  ThrowUnless(k.Integer("mtac_contract_version") == kContractVersion,
              source + ": metadata key mtac_contract_version: expected " +
                  std::to_string(kContractVersion) + ", got " + k.Text("mtac_contract_version"));
  DeploymentContract c;
  Reader r{k};
  VisitContract(c, r);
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
