#include "deploy/export_policy.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/version.h"
#include "deploy/deployment_contract.h"
#include "deploy/onnx_mlp.h"
#include "hrl/high_policy_file.h"
#include "policy/policy_file.h"

namespace mtac::deploy {
namespace {

namespace fs = std::filesystem;

struct PendingFile {
  fs::path path;
  std::string bytes;
  std::string what;
};

std::string Fingerprint(const fs::path& path) {
  const h5::Reader reader(path);
  return reader.HasAttribute("/", "fingerprint") ? reader.GetStringAttribute("/", "fingerprint")
                                                 : std::string();
}

std::vector<std::pair<std::string, std::string>> Props(const KeyValues& kv) {
  std::vector<std::pair<std::string, std::string>> props;
  for (const auto& e : kv) props.emplace_back(e.key, e.value);
  return props;
}

std::string Serialise(const onnx::ModelProto& model, const fs::path& path) {
  std::string bytes;
  ThrowUnless(model.SerializeToString(&bytes), path.string() + ": cannot serialise the model");
  return bytes;
}

// The graph and sidecar of one low-level policy file.
void AddLowLevel(const fs::path& policy_path, const fs::path& onnx_path, const std::string& label,
                 std::vector<PendingFile>& files) {
  const policy::LoadedPolicy p = policy::LoadPolicy(policy_path);
  DeploymentContract contract;
  try {
    contract = MakeContract(p.config, p.observation_size, p.action_size, Fingerprint(policy_path),
                            p.iteration);
  } catch (const Error& e) {
    throw Error(policy_path.string() + ": " +
                e.what());  // which file, for the controller's experts
  }
  const KeyValues kv = ToKeyValues(contract);
  const onnx::ModelProto model = MakeMlpModel(p.model->actor(), p.model->params(), p.config.name,
                                              contract.input_name, contract.output_name, Props(kv));
  files.push_back({onnx_path, Serialise(model, onnx_path), label + ": actor mean"});
  files.push_back({SidecarPath(onnx_path),
                   KeyValuesToYaml(kv, "mtac deployment contract of " + policy_path.string() +
                                           " (docs/deployment.md); the same keys are the "
                                           "metadata_props of " +
                                           onnx_path.filename().string()),
                   label + ": contract"});
}

void AddHighLevel(const fs::path& policy_path, const fs::path& onnx_path,
                  std::vector<PendingFile>& files) {
  const hrl::LoadedHighPolicy h = hrl::LoadHighPolicy(policy_path);
  const hrl::ControllerConfig& c = h.config.controller;
  std::vector<std::string> expert_files, action_names;
  for (int k = 0; k < h.experts->size(); ++k) {
    const std::string name = h.experts->names[k];
    fs::path expert_onnx = onnx_path;
    expert_onnx.replace_filename(onnx_path.stem().string() + "." + name + ".onnx");
    AddLowLevel(h.experts->paths[k], expert_onnx, "expert " + name, files);
    expert_files.push_back(expert_onnx.filename().string());
    action_names.push_back("confidence_" + name);
  }
  if (h.action_size > h.experts->size()) action_names.push_back("duration_raw");
  const policy::TrainExpertConfig& low = h.experts->low_level_config();
  const KeyValues kv = {
      {"mtac_contract_version", std::to_string(kContractVersion)},
      {"policy_name", h.config.name},
      {"policy_kind", "high_level"},
      {"policy_fingerprint", Fingerprint(policy_path)},
      {"policy_iteration", std::to_string(h.iteration)},
      {"mtac_version", version_info::kMtacVersion},
      {"input_name", "obs_high"},
      {"output_name", "action_high"},
      {"observation_size", std::to_string(h.observation_size)},
      {"action_size", std::to_string(h.action_size)},
      {"action_names", JoinNames(action_names), true},
      {"expert_names", JoinNames(h.experts->names), true},
      {"expert_files", JoinNames(expert_files), true},
      {"selector", c.selector},
      {"blend_temperature", JoinNumbers({c.blend_temperature})},
      {"observation_variant", c.observation},
      {"height_samples", c.height_samples ? "1" : "0"},
      {"history_duration_s", JoinNumbers({c.history.duration_s})},
      {"history_interval_s", JoinNumbers({c.history.interval_s})},
      {"duration_min_s", JoinNumbers({c.d_min_s})},
      {"duration_max_s", JoinNumbers({c.d_max_s})},
      {"control_period_s", JoinNumbers({low.sim.dt_s * low.sim.decimation})},
  };
  const onnx::ModelProto model = MakeMlpModel(h.model->actor(), h.model->params(), h.config.name,
                                              "obs_high", "action_high", Props(kv));
  files.push_back({onnx_path, Serialise(model, onnx_path), "high level: actor mean"});
  files.push_back({SidecarPath(onnx_path),
                   KeyValuesToYaml(kv, "mtac controller manifest of " + policy_path.string() +
                                           " (docs/deployment.md); the experts' contracts are "
                                           "beside their graphs"),
                   "high level: manifest"});
}

}  // namespace

fs::path SidecarPath(const fs::path& onnx_path) {
  fs::path p = onnx_path;
  return p.replace_extension(".yaml");
}

std::vector<ExportedFile> ExportPolicy(const fs::path& policy_path, const fs::path& onnx_path) {
  ThrowUnless(onnx_path.extension() == ".onnx",
              "export: --out " + onnx_path.string() + ": expected a file name ending in .onnx");
  const std::string schema = h5::Reader(policy_path).GetStringAttribute("/", "schema");
  std::vector<PendingFile> files;
  if (schema == policy::kPolicySchema) {
    AddLowLevel(policy_path, onnx_path, "policy", files);
  } else if (schema == hrl::kHighPolicySchema) {
    AddHighLevel(policy_path, onnx_path, files);
  } else {
    throw Error(policy_path.string() + ": schema is '" + schema + "', expected '" +
                policy::kPolicySchema + "' (train-expert) or '" + hrl::kHighPolicySchema +
                "' (train-high)");
  }
  // Every graph passed the checker: only now is anything written.
  std::vector<ExportedFile> written;
  for (const PendingFile& f : files) {
    WriteFileAtomic(f.path, f.bytes);
    written.push_back({f.path, f.what});
  }
  return written;
}

}  // namespace mtac::deploy
