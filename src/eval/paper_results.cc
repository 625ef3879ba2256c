#include "eval/paper_results.h"

#include "eval/cell_key.h"

namespace mtac::eval {

int PaperTableOf(const std::string& terrain_type) {
  if (terrain_type == "stairs") return 1;
  if (terrain_type == "bumpy") return 2;
  if (terrain_type == "steps") return 3;
  return 0;
}

std::string PaperResults::Validate() const {
  for (size_t i = 0; i < results.size(); ++i) {
    const PaperResult& r = results[i];
    const std::string key = "results[" + std::to_string(i) + "]";
    if (r.table == 0) return key + ".table: missing";
    if (r.policy_label.empty()) return key + ".policy_label: missing";
    if (r.terrain_type.empty()) return key + ".terrain_type: missing";
    if (r.difficulty_scale == 0.0) return key + ".difficulty_scale: missing";
    if (r.velocity_mps == 0.0) return key + ".velocity_mps: missing";
    if (r.table != PaperTableOf(r.terrain_type))
      return key + ".table: " + std::to_string(r.table) + " does not hold terrain_type " +
             r.terrain_type + " (stairs 1, bumpy 2, steps 3)";
    for (size_t j = 0; j < i; ++j) {
      const PaperResult& o = results[j];
      if (o.policy_label == r.policy_label && o.terrain_type == r.terrain_type &&
          SameDifficultyScale(o.difficulty_scale, r.difficulty_scale) &&
          SameSpeed(o.velocity_mps, r.velocity_mps))
        return key + ": the same cell as results[" + std::to_string(j) + "]";
    }
  }
  return "";
}

PaperResults LoadPaperResults(const std::filesystem::path& path) {
  config::LoadRequest request;
  request.config_path = path;
  return config::Load<PaperResults>(request);
}

std::optional<PaperResult> FindPaperResult(const PaperResults& paper, const std::string& label,
                                           const std::string& terrain_type, double scale,
                                           double velocity_mps) {
  for (const PaperResult& r : paper.results)
    if (r.policy_label == label && r.terrain_type == terrain_type &&
        SameDifficultyScale(r.difficulty_scale, scale) && SameSpeed(r.velocity_mps, velocity_mps))
      return r;
  return std::nullopt;
}

}  // namespace mtac::eval
