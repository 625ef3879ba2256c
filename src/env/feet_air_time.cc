#include "env/feet_air_time.h"

#include <algorithm>

namespace mtac::env {

double FeetAirTime::Update(const bool* contact, double dt_s, double target_air_time_s) {
  double reward = 0.0;
  for (size_t f = 0; f < air_time_s_.size(); ++f) {
    const bool filtered = contact[f] || last_contact_[f];
    last_contact_[f] = contact[f];
    const bool first_contact = air_time_s_[f] > 0.0 && filtered;
    air_time_s_[f] += dt_s;
    last_swing_s_[f] = first_contact ? air_time_s_[f] : 0.0;
    if (first_contact) reward += air_time_s_[f] - target_air_time_s;
    if (filtered) air_time_s_[f] = 0.0;
  }
  return reward;
}

void FeetAirTime::RestoreFoot(int foot, bool last_contact, double air_time_s, double last_swing_s) {
  last_contact_[foot] = last_contact;
  air_time_s_[foot] = air_time_s;
  last_swing_s_[foot] = last_swing_s;
}

void FeetAirTime::Reset() {
  std::fill(last_contact_.begin(), last_contact_.end(), false);
  std::fill(air_time_s_.begin(), air_time_s_.end(), 0.0);
  std::fill(last_swing_s_.begin(), last_swing_s_.end(), 0.0);
}

}  // namespace mtac::env
