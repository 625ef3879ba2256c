#include "report/high_level_training_plots.h"

#include <sstream>
#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "hrl/high_policy_file.h"
#include "report/gnuplot.h"

namespace mtac::report {
namespace {

struct Panel {
  std::vector<std::string> columns;
  const char* title;
};

}  // namespace

void WriteHighLevelTrainingCurves(const std::filesystem::path& high_policy,
                                  const std::filesystem::path& png) {
  const h5::Reader r =
      h5::Reader::OpenArtifact(high_policy, hrl::kHighPolicySchema, hrl::kHighPolicySchemaVersion);
  const std::vector<std::string> experts = r.GetStringsAttribute("/", "expert_names");
  std::vector<std::string> shares;
  for (const std::string& e : experts) shares.push_back("expert_share_" + e);
  const std::vector<Panel> panels = {
      {{"mean_return"}, "mean return per episode"},
      {{"success_rate", "success_rate_test_map"}, "success rate (all, test map)"},
      {{"fall_rate"}, "falls / ended episodes"},
      {{"time_to_goal_s"}, "time to goal of successes (s)"},
      {{"lin_vel_error_mps"}, "|v_xy - command| (m/s)"},
      {{"mean_duration_s"}, "mean decision duration d (s)"},
      {shares, "share of control steps per expert"}};
  const auto iteration = r.ReadArray<double>("/log/iteration").data;
  std::ostringstream s;
  s << "$d << EOD\n";
  std::vector<std::vector<double>> data;
  for (const Panel& p : panels)
    for (const std::string& c : p.columns) data.push_back(r.ReadArray<double>("/log/" + c).data);
  for (size_t i = 0; i < iteration.size(); ++i) {
    s << iteration[i];
    for (const auto& c : data) s << " " << c[i];
    s << "\n";
  }
  s << "EOD\nset multiplot layout 2,4 title 'high-level training: "
    << r.GetStringAttribute("/", "name") << "'\nset grid\nset xlabel 'iteration'\n";
  int column = 2;
  for (const Panel& p : panels) {
    s << "set title '" << p.title << "'\n"
      << (p.columns.size() > 1 ? "set key top left\n" : "unset key\n") << "plot ";
    for (size_t k = 0; k < p.columns.size(); ++k, ++column) {
      std::string label = p.columns[k];
      if (label.rfind("expert_share_", 0) == 0) label = label.substr(13);
      s << (k ? ", " : "") << "$d using 1:" << column << " with lines lw 2 title '" << label << "'";
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  RenderPng(s.str(), png, 1600, 800);
}

}  // namespace mtac::report
