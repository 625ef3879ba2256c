#pragma once
// legged_gym's feet-air-time bookkeeping (docs/previous_work.md, section 3.1) for one robot: a
// foot is in contact when its vertical contact force exceeds 1 N; the filtered contact is this
// step's OR the last step's; a first contact is a filtered contact while the accumulated air time
// is positive.

#include <vector>

namespace mtac::env {

class FeetAirTime {
 public:
  explicit FeetAirTime(int num_feet = 4)
      : last_contact_(num_feet, false), air_time_s_(num_feet, 0.0) {}

  // Advances one policy step of dt_s with this step's contacts (one per foot) and returns
  // sum over feet of (air_time - target_air_time_s) at first contacts.
  double Update(const bool* contact, double dt_s, double target_air_time_s = 0.5);
  // Air time of the step just completed at each first contact, else 0 (for gait statistics).
  const std::vector<double>& last_swing_times_s() const { return last_swing_s_; }
  void Reset();
  double air_time_s(int foot) const { return air_time_s_[foot]; }
  bool last_contact(int foot) const { return last_contact_[foot]; }
  // Restores one foot's state exactly (environment checkpoints).
  void RestoreFoot(int foot, bool last_contact, double air_time_s, double last_swing_s);
  int num_feet() const { return static_cast<int>(air_time_s_.size()); }

 private:
  std::vector<bool> last_contact_;
  std::vector<double> air_time_s_;
  std::vector<double> last_swing_s_ = std::vector<double>(last_contact_.size(), 0.0);
};

}  // namespace mtac::env
