#include "report/gait_diagram.h"

#include <algorithm>
#include <sstream>

#include "report/gnuplot.h"

namespace mtac::report {

void WriteGaitDiagram(const eval::RolloutRecorder& rec, int num_feet,
                      const std::vector<std::string>& foot_names, double dt_s, double window_s,
                      const std::string& title, const std::filesystem::path& png) {
  const int steps = rec.num_steps();
  const int first = std::max(0, steps - static_cast<int>(window_s / dt_s));
  std::ostringstream data;
  data << "$stance << EOD\n";
  for (int f = 0; f < num_feet; ++f) {
    int start = -1;
    for (int t = first; t <= steps; ++t) {
      const bool c = t < steps && rec.contact(t, 0, f);
      if (c && start < 0) start = t;
      if (!c && start >= 0) {
        data << start * dt_s << " " << f << " " << (t - start) * dt_s << "\n";
        start = -1;
      }
    }
  }
  data << "EOD\n";
  std::ostringstream s;
  s << data.str() << "set title '" << title << "'\nset xlabel 'time (s)'\nset ylabel 'foot'\n"
    << "set yrange [-0.6:" << num_feet - 0.4 << "]\nset ytics (";
  for (int f = 0; f < num_feet; ++f) s << (f ? ", " : "") << "'" << foot_names[f] << "' " << f;
  s << ")\nset xrange [" << first * dt_s << ":" << steps * dt_s << "]\nset grid xtics\nunset key\n"
    << "plot $stance using 1:2:3:(0) with vectors nohead lw 14 lc rgb '#2b6cb0'\n";
  RenderPng(s.str(), png, 1000, 320);
}

}  // namespace mtac::report
