#include "report/training_plots.h"

#include <sstream>

#include "core/hdf5_file.h"
#include "policy/policy_file.h"
#include "report/gnuplot.h"

namespace mtac::report {
namespace {

struct Panel {
  const char* column;
  const char* title;
};

constexpr Panel kPanels[] = {{"mean_step_reward", "reward per step"},
                             {"lin_vel_error_mps", "|v_xy - command| (m/s)"},
                             {"yaw_rate_error_rad_per_s", "|yaw rate - command| (rad/s)"},
                             {"terrain_level", "mean terrain level"},
                             {"mean_episode_length", "episode length (steps)"},
                             {"fall_rate", "falls / ended episodes"},
                             {"mean_swing_time_s", "swing time (s)"},
                             {"reward_feet_air_time", "feet air time reward / s"}};

}  // namespace

void WriteTrainingCurves(const std::vector<std::filesystem::path>& policies,
                         const std::filesystem::path& png) {
  std::ostringstream s;
  std::vector<std::string> names;
  for (size_t p = 0; p < policies.size(); ++p) {
    const h5::Reader r =
        h5::Reader::OpenArtifact(policies[p], policy::kPolicySchema, policy::kPolicySchemaVersion);
    names.push_back(r.GetStringAttribute("/", "name"));
    const auto iteration = r.ReadArray<double>("/log/iteration").data;
    s << "$d" << p << " << EOD\n";
    std::vector<std::vector<double>> columns;
    for (const Panel& panel : kPanels)
      columns.push_back(r.ReadArray<double>(std::string("/log/") + panel.column).data);
    for (size_t i = 0; i < iteration.size(); ++i) {
      s << iteration[i];
      for (const auto& c : columns) s << " " << c[i];
      s << "\n";
    }
    s << "EOD\n";
  }
  s << "set multiplot layout 2,4 title 'training curves'\nset grid\nset xlabel 'iteration'\n";
  int index = 0;
  for (const Panel& panel : kPanels) {
    s << "set title '" << panel.title << "'\n"
      << (index == 0 ? "set key top left\n" : "unset key\n") << "plot ";
    for (size_t p = 0; p < policies.size(); ++p)
      s << (p ? ", " : "") << "$d" << p << " using 1:" << index + 2 << " with lines lw 2 title '"
        << names[p] << "'";
    s << "\n";
    ++index;
  }
  s << "unset multiplot\n";
  RenderPng(s.str(), png, 1600, 800);
}

}  // namespace mtac::report
