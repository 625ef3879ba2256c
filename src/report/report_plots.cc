#include "report/report_plots.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "report/gnuplot.h"

namespace mtac::report {
namespace {

// A gnuplot single-quoted string.
std::string Quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    if (c == '\n') c = ' ';
    out += c;
  }
  return out + "'";
}

// Tic labels are format strings to gnuplot: a literal '%' is "%%".
std::string TicLabel(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '%' ? std::string("%%") : std::string(1, c);
  return out;
}

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

// $d: time, then (measured, commanded) v_x, v_y, yaw rate, then (position, target) per joint.
std::string RolloutBlock(const Evaluation& e, size_t row) {
  const EvalRollouts& r = e.rollouts;
  const size_t first = static_cast<size_t>(e.trials.rollout_offset[row]);
  const size_t count = static_cast<size_t>(e.trials.rollout_length[row]);
  const size_t joints = r.num_joints();
  std::ostringstream s;
  s << "$d << EOD\n";
  for (size_t k = first; k < first + count; ++k) {
    s << Number(r.t_s[k]);
    s << " " << Number(r.v_GB_B[3 * k]) << " " << Number(r.command[3 * k]);
    s << " " << Number(r.v_GB_B[3 * k + 1]) << " " << Number(r.command[3 * k + 1]);
    s << " " << Number(r.w_GB_B[3 * k + 2]) << " " << Number(r.command[3 * k + 2]);
    for (size_t j = 0; j < joints; ++j)
      s << " " << Number(r.joint_pos_rad[joints * k + j]) << " "
        << Number(r.joint_target_rad[joints * k + j]);
    s << "\n";
  }
  s << "EOD\n";
  return s.str();
}

// Measured (solid) against the command or PD target (dashed, column measured_column + 1).
void MeasuredVersusTarget(std::ostringstream& s, const std::string& title, int measured_column,
                          const char* ylabel, const char* target_name, bool key) {
  s << "set title " << Quote(title) << "\nset ylabel '" << ylabel << "'\n"
    << (key ? "set key top right\n" : "unset key\n") << "plot $d using 1:" << measured_column + 1
    << " with lines lw 2 dt 2 lc rgb '#d62728' title '" << target_name
    << "', $d using 1:" << measured_column
    << " with lines lw 1.5 lc rgb '#1f77b4' title 'measured'\n";
}

std::string JointPanel(const Evaluation& e, size_t joint, bool key) {
  std::ostringstream s;
  MeasuredVersusTarget(s, e.rollouts.joint_names[joint], 8 + 2 * static_cast<int>(joint),
                       "position (rad)", "target", key);
  return s.str();
}

}  // namespace

void WriteTrackingPlot(const Evaluation& e, size_t row, const std::string& title,
                       const std::filesystem::path& png) {
  const auto& names = e.rollouts.joint_names;
  std::vector<size_t> leg;
  for (size_t j = 0; j < names.size(); ++j)
    if (names[j].rfind("LF", 0) == 0 && leg.size() < 3) leg.push_back(j);
  if (leg.empty())
    for (size_t j = 0; j < names.size() && j < 3; ++j) leg.push_back(j);
  std::ostringstream s;
  s << RolloutBlock(e, row);
  s << "set multiplot layout 2,3 title " << Quote(title)
    << "\nset grid\nset xlabel 'time (s)'\nset offsets 0, 0, graph 0.05, graph 0.05\n";
  MeasuredVersusTarget(s, "v_x (base frame)", 2, "m/s", "command", true);
  MeasuredVersusTarget(s, "v_y (base frame)", 4, "m/s", "command", false);
  MeasuredVersusTarget(s, "yaw rate", 6, "rad/s", "command", false);
  for (size_t j : leg) s << JointPanel(e, j, false);
  s << "unset multiplot\n";
  RenderPng(s.str(), png, 1500, 800);
}

void WriteJointGridPlot(const Evaluation& e, size_t row, const std::string& title,
                        const std::filesystem::path& png) {
  const size_t joints = e.rollouts.num_joints();
  const size_t rows = (joints + 2) / 3;
  std::ostringstream s;
  s << RolloutBlock(e, row);
  s << "set multiplot layout " << rows << ",3 title " << Quote(title)
    << "\nset grid\nset xlabel 'time (s)'\nset offsets 0, 0, graph 0.05, graph 0.05\n";
  for (size_t j = 0; j < joints; ++j) s << JointPanel(e, j, j == 0);
  s << "unset multiplot\n";
  RenderPng(s.str(), png, 1500, static_cast<int>(250 * std::max<size_t>(rows, 1) + 50));
}

void WriteCompletionChart(const std::string& title, const std::vector<std::string>& groups,
                          const std::vector<std::string>& series,
                          const std::vector<CompletionBar>& bars,
                          const std::filesystem::path& png) {
  const double n = static_cast<double>(std::max<size_t>(series.size(), 1));
  const double width = 0.8 / n;
  const auto x_of = [&](const CompletionBar& b) {
    return static_cast<double>(b.group) + (static_cast<double>(b.series) - (n - 1.0) / 2.0) * width;
  };
  std::ostringstream s;
  for (size_t k = 0; k < series.size(); ++k) {
    s << "$bars" << k << " << EOD\n";
    for (const auto& b : bars)
      if (b.series == k)
        s << Number(x_of(b)) << " " << Number(100 * b.rate) << " " << Number(100 * b.lower) << " "
          << Number(100 * b.upper) << "\n";
    s << "EOD\n$paper" << k << " << EOD\n";
    for (const auto& b : bars)
      if (b.series == k && !std::isnan(b.paper))
        s << Number(x_of(b)) << " " << Number(100 * b.paper) << "\n";
    s << "EOD\n";
  }
  s << "set title " << Quote(title) << "\nset grid ytics\nset yrange [0:110]\n"
    << "set ylabel 'completion rate (%)'\nset xrange [-0.6:" << Number(groups.size() - 0.4)
    << "]\nset boxwidth " << Number(width * 0.95) << " absolute\n"
    << "set style fill solid 0.6 border -1\nset key outside right top\nset xtics (";
  for (size_t g = 0; g < groups.size(); ++g)
    s << (g ? ", " : "") << Quote(TicLabel(groups[g])) << " " << g;
  s << ")\nplot ";
  bool first = true;
  const auto add = [&](const std::string& term) {
    s << (first ? "" : ", ") << term;
    first = false;
  };
  for (size_t k = 0; k < series.size(); ++k) {
    bool has_bar = false, has_paper = false;
    for (const auto& b : bars)
      if (b.series == k) {
        has_bar = true;
        has_paper = has_paper || !std::isnan(b.paper);
      }
    const std::string color = " lc " + std::to_string(k + 1);
    const std::string id = std::to_string(k);
    if (has_bar) {
      add("$bars" + id + " using 1:2 with boxes" + color + " title " + Quote(series[k]));
      add("$bars" + id + " using 1:2:3:4 with yerrorbars lc rgb 'black' pt -1 notitle");
    }
    if (has_paper)
      add("$paper" + id + " using 1:2 with points pt 9 ps 2" + color + " title " +
          Quote(series[k] + " (paper)"));
  }
  if (first) add("NaN notitle");
  s << "\n";
  RenderPng(s.str(), png, 1100, 550);
}

}  // namespace mtac::report
