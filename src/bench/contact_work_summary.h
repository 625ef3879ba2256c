#pragma once
// The simulator's contact work (sim/contact_work.h) as per-step means, for `mtac bench sim` and
// `mtac bench train`: what makes a physics step on one terrain dearer than on another.

#include <string>

#include "sim/contact_work.h"

namespace mtac::bench {

struct ContactWorkSummary {
  double touching_points_per_step = 0.0;  // m, over all physics steps
  double share_in_contact = 0.0;          // of the physics steps
  double solves_per_contact_step = 0.0;   // implicit solve rounds, over steps in contact
  double rows_per_solve = 0.0;            // cube root of the mean (3m)^3: the typical LU size
  double refreshes_per_step = 0.0;        // Delassus rebuilds, over all physics steps
  double minv_columns_per_step = 0.0;     // M^-1 solves for the rebuilds, over all physics steps
};

ContactWorkSummary Summarize(const sim::ContactWork& work);

// "points/step 4.1, in contact 100 %, solves/contact step 2.3, rows/solve 14.2, ..." (one line).
std::string ToText(const ContactWorkSummary& s);
// {"touching_points_per_step": 4.1, ...} (one JSON object).
std::string ToJson(const ContactWorkSummary& s);

}  // namespace mtac::bench
