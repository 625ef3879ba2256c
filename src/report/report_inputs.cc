#include "report/report_inputs.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <set>

#include "core/config.h"
#include "core/config_recipe.h"
#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "hrl/high_policy_file.h"
#include "policy/policy_file.h"
#include "policy/train_expert_config.h"

namespace mtac::report {
namespace {

int64_t YamlInt(const YAML::Node& root, const char* section, const char* key, int64_t fallback) {
  const YAML::Node node = root[section] ? root[section][key] : YAML::Node();
  int64_t value = fallback;
  if (node && node.IsScalar()) config::detail::ParseInt64(node.Scalar(), value);
  return value;
}

// The profile in `profiles_dir` whose train_expert budget (robots, iterations) matches.
std::string MatchProfile(const std::filesystem::path& profiles_dir, int64_t num_envs,
                         int64_t max_iterations) {
  const policy::TrainExpertConfig defaults;
  std::error_code ec;
  if (!std::filesystem::is_directory(profiles_dir, ec)) return "not recorded";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(profiles_dir, ec))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    try {
      const YAML::Node section = YAML::LoadFile(file.string())["train_expert"];
      if (!section || !section.IsMap()) continue;
      if (YamlInt(section, "env", "num_envs", defaults.env.num_envs) == num_envs &&
          YamlInt(section, "train", "max_iterations", defaults.train.max_iterations) ==
              max_iterations)
        return file.stem().string() + " (by budget)";
    } catch (const YAML::Exception&) {
    }
  }
  return "custom";
}

}  // namespace

ReportInputs ReadReportInputs(const Evaluation& e, const std::filesystem::path& profiles_dir) {
  std::vector<std::string> paths = e.provenance.input_paths;
  for (const auto& file : e.trials.policy_file)
    if (std::find(paths.begin(), paths.end(), file) == paths.end()) paths.push_back(file);
  ReportInputs inputs;
  for (const auto& path : paths) {
    // Which evaluated policies used the file, on which terrain types.
    std::map<std::string, std::set<std::string>> users;
    for (size_t i = 0; i < e.trials.size(); ++i)
      if (e.trials.policy_file[i] == path)
        users[e.policies[static_cast<size_t>(e.trials.policy[i])].name].insert(
            e.trials.terrain_type[i]);
    std::string used_by;
    for (const auto& [name, types] : users) {
      used_by += (used_by.empty() ? "" : "; ") + name + " (";
      bool first = true;
      for (const auto& type : types) {
        used_by += (first ? "" : ", ") + type;
        first = false;
      }
      used_by += ")";
    }
    if (!std::filesystem::exists(path)) {
      inputs.notes.push_back("`" + path + "`: file missing, no training curves");
      continue;
    }
    // A policy retrained since the evaluation would pair its new curves with the old trials.
    CheckRecordedInput(e.provenance, e.path, path, "re-run evaluate before the report");
    try {
      const h5::Reader r(path);
      const std::string schema =
          r.HasAttribute("/", "schema") ? r.GetStringAttribute("/", "schema") : "";
      if (schema == "mtac.terrain" && used_by.empty()) {
        inputs.terrains.push_back(path);
        continue;
      }
      const bool low_level = schema == policy::kPolicySchema;
      if (!low_level && (used_by.empty() || !r.HasAttribute("/", "config_yaml"))) {
        inputs.notes.push_back("`" + path + "`: schema '" + schema + "', not " +
                               policy::kPolicySchema + ": no training curves");
        continue;
      }
      // A low-level policy, or another policy artifact the trials used (the high-level MTAC
      // controller): its provenance goes into the table either way.
      PolicyFileInfo info;
      info.path = path;
      info.used_by = used_by.empty() ? "-" : used_by;
      const Provenance p = ReadProvenance(r);
      info.name = r.HasAttribute("/", "name") ? r.GetStringAttribute("/", "name") : "";
      const YAML::Node config = YAML::Load(p.config_yaml);
      const policy::TrainExpertConfig defaults;
      info.num_envs = YamlInt(config, "env", "num_envs", low_level ? defaults.env.num_envs : 0);
      info.max_iterations =
          YamlInt(config, "train", "max_iterations", low_level ? defaults.train.max_iterations : 0);
      info.iteration =
          r.Has("/progress/iteration") ? r.ReadScalar<int64_t>("/progress/iteration") : -1;
      info.seed = p.seed;
      info.git_commit = p.git_commit + (p.git_dirty ? " (dirty)" : "");
      info.created_utc = p.created_utc;
      if (const auto recipe = ReadConfigRecipe(r))
        info.profile = DescribeConfigRecipe(*recipe);
      else  // written before recipes were recorded
        info.profile =
            low_level ? MatchProfile(profiles_dir, info.num_envs, info.max_iterations) : "-";
      if (!low_level) {
        inputs.others.push_back(info);
        if (schema != hrl::kHighPolicySchema)  // high-level policies get curves of their own
          inputs.notes.push_back("`" + path + "`: schema '" + schema + "', not " +
                                 policy::kPolicySchema + ": no training curves");
        continue;
      }
      if (!r.Has("/log/iteration")) {
        inputs.others.push_back(info);
        inputs.notes.push_back("`" + path + "`: no training log, no training curves");
        continue;
      }
      inputs.policies.push_back(info);
    } catch (const Error& error) {
      inputs.notes.push_back("`" + path + "`: unreadable (" + error.what() +
                             "), no training curves");
    } catch (const YAML::Exception& error) {
      inputs.notes.push_back("`" + path + "`: config_yaml unreadable (" + error.msg + ")");
    }
  }
  return inputs;
}

}  // namespace mtac::report
