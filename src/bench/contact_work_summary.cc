#include "bench/contact_work_summary.h"

#include <cmath>
#include <cstdio>

namespace mtac::bench {

ContactWorkSummary Summarize(const sim::ContactWork& w) {
  const auto ratio = [](int64_t a, int64_t b) {
    return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : 0.0;
  };
  ContactWorkSummary s;
  s.touching_points_per_step = ratio(w.touching_points, w.physics_steps);
  s.share_in_contact = ratio(w.steps_in_contact, w.physics_steps);
  s.solves_per_contact_step = ratio(w.solves, w.steps_in_contact);
  s.rows_per_solve = std::cbrt(ratio(w.solve_rows_cubed, w.solves));
  s.refreshes_per_step = ratio(w.delassus_refreshes, w.physics_steps);
  s.minv_columns_per_step = ratio(w.minv_columns, w.physics_steps);
  return s;
}

std::string ToText(const ContactWorkSummary& s) {
  char line[320];
  std::snprintf(line, sizeof line,
                "touching points/step %.2f, in contact %.0f %% of steps, solves/contact step "
                "%.2f, rows/solve %.1f, Delassus refreshes/step %.3f (%.1f M^-1 columns/step)",
                s.touching_points_per_step, 100.0 * s.share_in_contact, s.solves_per_contact_step,
                s.rows_per_solve, s.refreshes_per_step, s.minv_columns_per_step);
  return line;
}

std::string ToJson(const ContactWorkSummary& s) {
  char line[400];
  std::snprintf(line, sizeof line,
                "{\"touching_points_per_step\": %.4f, \"share_in_contact\": %.4f, "
                "\"solves_per_contact_step\": %.4f, \"rows_per_solve\": %.3f, "
                "\"refreshes_per_step\": %.5f, \"minv_columns_per_step\": %.4f}",
                s.touching_points_per_step, s.share_in_contact, s.solves_per_contact_step,
                s.rows_per_solve, s.refreshes_per_step, s.minv_columns_per_step);
  return line;
}

}  // namespace mtac::bench
