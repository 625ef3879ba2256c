#include "report/curriculum_table.h"

#include <algorithm>
#include <vector>

#include "core/hdf5_file.h"
#include "policy/policy_file.h"
#include "report/report_text.h"

namespace mtac::report {
namespace {

std::string Share(double numerator, double denominator) {
  return denominator > 0.0 ? Percent(numerator / denominator) : "-";
}

}  // namespace

report::Table CurriculumOutcomeTable(const std::filesystem::path& policy, int num_last_iterations) {
  const h5::Reader r =
      h5::Reader::OpenArtifact(policy, policy::kPolicySchema, policy::kPolicySchemaVersion);
  report::Table t;
  if (!r.Has("/log/level_episodes_0")) return t;
  const size_t num_rows = r.ReadArray<double>("/log/iteration").data.size();
  const size_t first = num_rows - std::min<size_t>(num_rows, std::max(num_last_iterations, 1));
  const auto sum = [&](const std::string& name) {
    const auto column = r.ReadArray<double>("/log/" + name).data;
    double total = 0.0;
    for (size_t i = first; i < column.size(); ++i) total += column[i];
    return total;
  };
  t.header = {"level", "time share", "episodes", "falls", "promoted", "demoted", "neither"};
  t.align = {report::Align::kRight, report::Align::kRight, report::Align::kRight,
             report::Align::kRight, report::Align::kRight, report::Align::kRight,
             report::Align::kRight};
  for (int level = 0; r.Has("/log/level_episodes_" + std::to_string(level)); ++level) {
    const std::string l = std::to_string(level);
    const double episodes = sum("level_episodes_" + l);
    const double promoted = sum("level_promotions_" + l);
    const double demoted = sum("level_demotions_" + l);
    const double share = sum("level_fraction_" + l) / static_cast<double>(num_rows - first);
    t.AddRow({l, Percent(share), std::to_string(static_cast<long>(episodes)),
              Share(sum("level_falls_" + l), episodes), Share(promoted, episodes),
              Share(demoted, episodes), Share(episodes - promoted - demoted, episodes)});
  }
  return t;
}

}  // namespace mtac::report
