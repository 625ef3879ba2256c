#pragma once
// How much contact work the physics steps did: counts summed over robots and physics steps, for
// the benchmarks (`mtac bench sim`, `mtac bench train`; reports/benchmarks.md). Counting never
// changes a result: the counters are written, never read, by the step.

#include <cstdint>

namespace mtac::sim {

struct ContactWork {
  int64_t physics_steps = 0;
  int64_t steps_in_contact = 0;    // steps with at least one touching point
  int64_t touching_points = 0;     // summed over steps: m of each step
  int64_t solves = 0;              // linear solves of the implicit contact problem (rounds)
  int64_t solve_rows_cubed = 0;    // sum over solves of (3m)^3: the factorisations' work
  int64_t delassus_refreshes = 0;  // rebuilds of the cached A = J M^-1 J^T
  int64_t minv_columns = 0;        // M^-1 solves of those rebuilds (3 per cached point)

  ContactWork& operator+=(const ContactWork& o) {
    physics_steps += o.physics_steps;
    steps_in_contact += o.steps_in_contact;
    touching_points += o.touching_points;
    solves += o.solves;
    solve_rows_cubed += o.solve_rows_cubed;
    delassus_refreshes += o.delassus_refreshes;
    minv_columns += o.minv_columns;
    return *this;
  }
};

}  // namespace mtac::sim
