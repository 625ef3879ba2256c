#include "sim/initial_state.h"

namespace mtac::sim {

InitialState SampleInitialState(const RobotModel& model, const Vec3& origin_G, Rng& rng,
                                const InitialStateRandomisation& params) {
  InitialState s;
  s.joint_pos_rad.resize(model.num_dofs());
  for (int dof = 0; dof < model.num_dofs(); ++dof)
    s.joint_pos_rad[dof] = model.default_joint_pos_rad[model.dof_joint[dof]] *
                           rng.Uniform(params.joint_pos_scale_min, params.joint_pos_scale_max);
  const double r = params.spawn_half_range_m;
  const double x = rng.Uniform(-r, r), y = rng.Uniform(-r, r);
  s.p_GB_G = origin_G + Vec3(x, y, params.spawn_height_m);
  const double v = params.base_velocity_half_range;
  for (int i = 0; i < 3; ++i) s.v_GB_G[i] = rng.Uniform(-v, v);
  for (int i = 0; i < 3; ++i) s.w_GB_G[i] = rng.Uniform(-v, v);
  return s;
}

}  // namespace mtac::sim
