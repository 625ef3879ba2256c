#include "eval/trial_rollout.h"

#include <type_traits>

#include "core/error.h"

namespace mtac::eval {

template <class F>
void TrialRollout::ForEachColumn(int num_dofs, int num_feet, int num_bodies, F&& f) {
  f(&TrialRollout::t_s_, 1, "t_s");
  f(&TrialRollout::p_GB_G_, 3, "p_GB_G");
  f(&TrialRollout::rpy_GB_rad_, 3, "rpy_GB_rad");
  f(&TrialRollout::v_GB_B_, 3, "v_GB_B");
  f(&TrialRollout::w_GB_B_, 3, "w_GB_B");
  f(&TrialRollout::command_, 3, "command");
  f(&TrialRollout::joint_pos_rad_, num_dofs, "joint_pos_rad");
  f(&TrialRollout::joint_target_rad_, num_dofs, "joint_target_rad");
  f(&TrialRollout::foot_contact_, num_feet, "foot_contact");
  f(&TrialRollout::body_contact_force_N_, num_bodies, "body_contact_force_N");
  f(&TrialRollout::foot_contact_force_G_, 3 * num_feet, "foot_contact_force_G");
  f(&TrialRollout::active_expert_, 1, "active_expert");
  f(&TrialRollout::terrain_family_, 1, "terrain_family");
}

void TrialRollout::Reserve(int64_t n) {
  t_s_.reserve(n);
  for (auto* v : {&p_GB_G_, &rpy_GB_rad_, &v_GB_B_, &w_GB_B_, &command_}) v->reserve(3 * n);
  joint_pos_rad_.reserve(num_dofs_ * n);
  joint_target_rad_.reserve(num_dofs_ * n);
  foot_contact_.reserve(num_feet_ * n);
  body_contact_force_N_.reserve(num_bodies_ * n);
  foot_contact_force_G_.reserve(3 * num_feet_ * n);
  active_expert_.reserve(n);
  terrain_family_.reserve(n);
}

void TrialRollout::Append(const TrialSample& s) {
  t_s_.push_back(s.t_s);
  p_GB_G_.insert(p_GB_G_.end(), s.p_GB_G, s.p_GB_G + 3);
  rpy_GB_rad_.insert(rpy_GB_rad_.end(), s.rpy_GB_rad, s.rpy_GB_rad + 3);
  v_GB_B_.insert(v_GB_B_.end(), s.v_GB_B, s.v_GB_B + 3);
  w_GB_B_.insert(w_GB_B_.end(), s.w_GB_B, s.w_GB_B + 3);
  command_.insert(command_.end(), s.command, s.command + 3);
  for (int k = 0; k < num_dofs_; ++k) {
    joint_pos_rad_.push_back(static_cast<float>(s.joint_pos_rad[k]));
    joint_target_rad_.push_back(static_cast<float>(s.joint_target_rad[k]));
  }
  foot_contact_.insert(foot_contact_.end(), s.foot_contact, s.foot_contact + num_feet_);
  body_contact_force_N_.insert(body_contact_force_N_.end(), s.body_contact_force_N,
                               s.body_contact_force_N + num_bodies_);
  foot_contact_force_G_.insert(foot_contact_force_G_.end(), s.foot_contact_force_G,
                               s.foot_contact_force_G + 3 * num_feet_);
  active_expert_.push_back(s.active_expert);
  terrain_family_.push_back(s.terrain_family);
}

void TrialRollout::WriteAll(h5::Writer& w, const std::string& g,
                            const std::vector<const TrialRollout*>& rollouts, int num_dofs,
                            int num_feet, int num_bodies) {
  hsize_t total = 0;
  for (const TrialRollout* r : rollouts) total += r->size();
  auto gather = [&](auto member, int width, const char* name) {
    using T = typename std::remove_reference_t<decltype(rollouts[0]->*member)>::value_type;
    std::vector<T> all;
    all.reserve(total * width);
    for (const TrialRollout* r : rollouts)
      all.insert(all.end(), (r->*member).begin(), (r->*member).end());
    if (width == 1)
      w.WriteArray(g + "/" + name, all.data(), {total});
    else
      w.WriteArray(g + "/" + name, all.data(), {total, static_cast<hsize_t>(width)});
  };
  ForEachColumn(num_dofs, num_feet, num_bodies, gather);
}

std::vector<std::unique_ptr<TrialRollout>> TrialRollout::ReadAll(
    const h5::Reader& r, const std::string& g, const std::vector<int64_t>& offsets,
    const std::vector<int64_t>& lengths, int num_dofs, int num_feet, int num_bodies) {
  std::vector<std::unique_ptr<TrialRollout>> out;
  for (size_t k = 0; k < offsets.size(); ++k)
    out.push_back(std::make_unique<TrialRollout>(num_dofs, num_feet, num_bodies));
  auto scatter = [&](auto member, int width, const char* name) {
    using T = typename std::remove_reference_t<decltype(out[0].get()->*member)>::value_type;
    // int8 datasets read back through int32 (HDF5 converts exactly).
    using Stored = std::conditional_t<std::is_same_v<T, int8_t>, int32_t, T>;
    const auto a = r.ReadArray<Stored>(g + "/" + name);
    for (size_t k = 0; k < offsets.size(); ++k) {
      const size_t begin = static_cast<size_t>(offsets[k]) * width,
                   end = begin + static_cast<size_t>(lengths[k]) * width;
      if (offsets[k] < 0 || lengths[k] < 0 || end > a.data.size())
        throw Error(r.path().string() + ": dataset " + g + "/" + name +
                    " is shorter than its trials' rollout ranges");
      auto& dst = out[k].get()->*member;
      dst.clear();
      for (size_t i = begin; i < end; ++i) dst.push_back(static_cast<T>(a.data[i]));
    }
  };
  ForEachColumn(num_dofs, num_feet, num_bodies, scatter);
  return out;
}

}  // namespace mtac::eval
