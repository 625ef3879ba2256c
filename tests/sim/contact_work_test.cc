// The contact-work counters (sim/contact_work.h) count what the physics steps did.
#include <catch2/catch.hpp>

#include "sim_test_util.h"

namespace mtac::sim {
namespace {

TEST_CASE("contact work counts the steps, touches, solves and Delassus rebuilds", "[sim]") {
  const auto model = test::AnymalModel();
  const auto field = test::FlatField();
  RobotBatch batch(model, &field, 2, 2);
  InitialState s;
  s.p_GB_G = Vec3(0, 0, 0.56);
  batch.SetInitialState(0, s);
  s.p_GB_G = Vec3(0.5, 1.0, 0.56);
  batch.SetInitialState(1, s);
  batch.StepPhysics(100);  // land and settle
  batch.ResetContactWork();
  CHECK(batch.contact_work().physics_steps == 0);
  const int steps = 200;
  long touching = 0;
  for (int k = 0; k < steps; ++k) {
    batch.StepPhysics(1);
    for (int i = 0; i < 2; ++i) touching += batch.data(i).num_touching_points;
  }
  const ContactWork w = batch.contact_work();
  CHECK(w.physics_steps == 2 * steps);
  CHECK(w.touching_points == touching);
  CHECK(touching >= 2 * steps * 4);  // both robots stand on four feet throughout
  CHECK(w.steps_in_contact == 2 * steps);
  // Each contact step solves at least once and at most friction_passes + 2 m times.
  CHECK(w.solves >= w.steps_in_contact);
  CHECK(w.solves <=
        w.touching_points * 2 + w.steps_in_contact * model->config.contact.friction_passes);
  CHECK(w.solve_rows_cubed >= w.solves * 12 * 12 * 12);  // m >= 4: at least 12 rows per solve
  // Standing still, A is rebuilt every delassus_refresh_steps steps and only then; each rebuild
  // solves M^-1 for three columns per cached point (the touching points, the four feet among them).
  const int refresh = model->config.contact.delassus_refresh_steps;
  CHECK(w.delassus_refreshes >= 2 * (steps / refresh));
  CHECK(w.delassus_refreshes <= 2 * (steps / refresh + 1));
  CHECK(w.minv_columns >= 3 * 4 * w.delassus_refreshes);
  CHECK(w.minv_columns <= 3 * kMaxContactPoints * w.delassus_refreshes);
}

}  // namespace
}  // namespace mtac::sim
