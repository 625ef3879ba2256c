#include "report/tracking_figures.h"

#include <algorithm>
#include <cmath>

#include "report/report_text.h"
#include "report/terrain_tables.h"

namespace mtac::report {

std::vector<TrackingFigure> PlanTrackingFigures(const Evaluation& e,
                                                const std::vector<std::string>& terrains,
                                                const eval::PaperResults& paper) {
  std::vector<int> order(e.policies.size());
  for (size_t p = 0; p < order.size(); ++p) order[p] = static_cast<int>(p);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return PolicyRank(paper, e.policies[static_cast<size_t>(a)].label, a) <
           PolicyRank(paper, e.policies[static_cast<size_t>(b)].label, b);
  });
  std::vector<TrackingFigure> figures;
  for (const auto& type : terrains)
    for (int p : order) {
      const int64_t row = RepresentativeTrial(e, p, type);
      if (row < 0) continue;
      const size_t i = static_cast<size_t>(row);
      const EvalPolicy& policy = e.policies[static_cast<size_t>(p)];
      const EvalTrials& t = e.trials;
      TrackingFigure f;
      f.row = i;
      const std::string slug = Slug(policy.name) + "_" + Slug(type);
      f.tracking_png = "tracking_" + slug + ".png";
      f.joints_png = "joints_" + slug + ".png";
      f.heading = policy.label + " (" + policy.name + ") on " + TerrainTitle(type);
      f.title = f.heading + ": " +
                (std::isnan(t.difficulty_scale[i])
                     ? std::string()
                     : "difficulty " + Percent(t.difficulty_scale[i]) + ", ") +
                Format("%.2f", t.velocity_mps[i]) + " m/s, trial " + std::to_string(t.trial[i]) +
                ", course " + t.course_name[i] + ": " + t.outcome[i];
      figures.push_back(f);
    }
  return figures;
}

}  // namespace mtac::report
