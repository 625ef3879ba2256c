#include "report/replay_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "report/report_text.h"

namespace mtac::report {
namespace {

constexpr double kFailureWindow_s = 8.0;

double TrialLength_s(const Evaluation& e, int64_t row) {
  return std::max<double>(0.0, static_cast<double>(e.trials.rollout_length[row] - 1)) *
         e.rollouts.dt_s;
}

// "100 %, 0.75 m/s, trial 3" (no difficulty on the held-out test map).
std::string TrialInCell(const Evaluation& e, int64_t row) {
  const EvalTrials& t = e.trials;
  const double scale = t.difficulty_scale[row];
  char cell[96];
  if (std::isfinite(scale))
    std::snprintf(cell, sizeof(cell), "%.0f %%, %.2f m/s, trial %d", 100.0 * scale,
                  t.velocity_mps[row], t.trial[row]);
  else
    std::snprintf(cell, sizeof(cell), "%.2f m/s, trial %d", t.velocity_mps[row], t.trial[row]);
  return cell;
}

std::string Describe(const Evaluation& e, int64_t row) {
  const EvalTrials& t = e.trials;
  std::string s = e.policies[t.policy[row]].label;
  s += ", ";
  s += t.terrain_type[row];
  s += " ";
  s += TrialInCell(e, row);
  s += ": ";
  s += t.outcome[row];
  return s;
}

}  // namespace

ReplayPlan PlanReplays(const Evaluation& e, const std::vector<std::string>& terrain_types) {
  const EvalTrials& t = e.trials;
  ReplayPlan plan;
  for (const std::string& type : terrain_types) {
    std::vector<int> order;  // policies on this terrain, in file order
    for (size_t i = 0; i < t.size(); ++i)
      if (t.terrain_type[i] == type && t.rollout_length[i] > 0 &&
          std::find(order.begin(), order.end(), t.policy[i]) == order.end())
        order.push_back(t.policy[i]);
    for (int policy : order)
      for (bool finished : {true, false})
        for (size_t i = 0; i < t.size(); ++i)
          if (t.policy[i] == policy && t.terrain_type[i] == type && t.rollout_length[i] > 0 &&
              (t.success[i] != 0) == finished) {
            plan.replays.push_back({e.policies[policy].label, type, finished,
                                    static_cast<int64_t>(i),
                                    "replays/" + Slug(e.policies[policy].name) + "_" + Slug(type) +
                                        (finished ? "_finished" : "_failed") + ".html",
                                    TrialInCell(e, static_cast<int64_t>(i))});
            break;
          }
    if (order.empty()) continue;
    // The filmstrip: the first differing pair of the first two policies, hardest scale first.
    int64_t chosen = -1;
    std::string caption;
    if (order.size() >= 2) {
      std::vector<size_t> rows;
      for (size_t i = 0; i < t.size(); ++i)
        if (t.terrain_type[i] == type && t.policy[i] == order[0] && t.rollout_length[i] > 0)
          rows.push_back(i);
      std::stable_sort(rows.begin(), rows.end(), [&](size_t a, size_t b) {
        const double sa = std::isfinite(t.difficulty_scale[a]) ? t.difficulty_scale[a] : 0.0;
        const double sb = std::isfinite(t.difficulty_scale[b]) ? t.difficulty_scale[b] : 0.0;
        return sa > sb;
      });
      for (size_t a : rows) {
        for (size_t b = 0; b < t.size() && chosen < 0; ++b) {
          const bool same_key = t.policy[b] == order[1] && t.terrain_type[b] == type &&
                                t.trial[b] == t.trial[a] && t.course[b] == t.course[a] &&
                                t.velocity_mps[b] == t.velocity_mps[a] && t.rollout_length[b] > 0;
          if (!same_key || (t.success[a] != 0) == (t.success[b] != 0)) continue;
          const size_t failed = t.success[a] ? b : a, other = t.success[a] ? a : b;
          chosen = static_cast<int64_t>(failed);
          caption = Describe(e, failed) + " (" + e.policies[t.policy[other]].label +
                    " finished the same trial)";
        }
        if (chosen >= 0) break;
      }
    }
    if (chosen < 0) {
      chosen = RepresentativeTrial(e, order[0], type);
      if (chosen < 0) continue;
      caption = Describe(e, chosen) +
                " (the representative trial; no trial ended differently "
                "for the table's first two policies)";
    }
    FilmstripPlan f;
    f.terrain_type = type;
    f.trial = chosen;
    f.to_s = TrialLength_s(e, chosen);
    f.from_s = t.success[chosen] ? 0.0 : std::max(0.0, f.to_s - kFailureWindow_s);
    f.png = "filmstrip_" + Slug(type) + ".png";
    f.page = "replays/filmstrip_" + Slug(type) + ".html";
    for (const ReplayLink& link : plan.replays)
      if (link.trial == chosen) f.page = link.file;
    f.caption = caption;
    plan.filmstrips.push_back(f);
  }
  return plan;
}

}  // namespace mtac::report
