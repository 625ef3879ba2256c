#include "rl/episode_stats.h"

#include <algorithm>
#include <numeric>

#include "core/error.h"

namespace mtac::rl {

void EpisodeStats::Record(const float* rewards, const uint8_t* dones) {
  for (size_t i = 0; i < returns_.size(); ++i) {
    returns_[i] += rewards[i];
    lengths_[i] += 1;
    if (!dones[i]) continue;
    window_returns_[window_next_] = returns_[i];
    window_lengths_[window_next_] = static_cast<double>(lengths_[i]);
    window_next_ = (window_next_ + 1) % kWindow;
    window_size_ = std::min(window_size_ + 1, kWindow);
    returns_[i] = 0.0;
    lengths_[i] = 0;
    ++num_completed_;
  }
}

void EpisodeStats::ResetRunning() {
  std::fill(returns_.begin(), returns_.end(), 0.0);
  std::fill(lengths_.begin(), lengths_.end(), 0);
}

void EpisodeStats::Save(h5::Writer& w, const std::string& g) const {
  w.WriteArray(g + "/running_return", returns_);
  w.WriteArray(g + "/running_length", lengths_);
  std::vector<double> r, l;  // oldest first
  const int first = window_size_ < kWindow ? 0 : window_next_;
  for (int k = 0; k < window_size_; ++k) {
    r.push_back(window_returns_[(first + k) % kWindow]);
    l.push_back(window_lengths_[(first + k) % kWindow]);
  }
  w.WriteArray(g + "/window_return", r);
  w.WriteArray(g + "/window_length", l);
  w.WriteScalar(g + "/completed", num_completed_);
}

void EpisodeStats::Load(const h5::Reader& r, const std::string& g) {
  const auto returns = r.ReadArray<double>(g + "/running_return").data;
  const auto lengths = r.ReadArray<int64_t>(g + "/running_length").data;
  const auto window_r = r.ReadArray<double>(g + "/window_return").data;
  const auto window_l = r.ReadArray<double>(g + "/window_length").data;
  const int64_t completed = r.ReadScalar<int64_t>(g + "/completed");
  if (returns.size() != returns_.size() || lengths.size() != lengths_.size())
    throw Error(r.path().string() + ": " + g + "/running_return: expected " +
                std::to_string(returns_.size()) + " environments");
  if (window_r.size() > static_cast<size_t>(kWindow) || window_l.size() != window_r.size())
    throw Error(r.path().string() + ": " + g + "/window_return: expected at most " +
                std::to_string(kWindow) + " episodes, as many as window_length");
  returns_ = returns;
  lengths_ = lengths;
  window_size_ = static_cast<int>(window_r.size());
  std::copy(window_r.begin(), window_r.end(), window_returns_.begin());
  std::copy(window_l.begin(), window_l.end(), window_lengths_.begin());
  window_next_ = window_size_ % kWindow;
  num_completed_ = completed;
}

double EpisodeStats::mean_return() const {
  if (window_size_ == 0) return 0.0;
  return std::accumulate(window_returns_.begin(), window_returns_.begin() + window_size_, 0.0) /
         window_size_;
}

double EpisodeStats::mean_length() const {
  if (window_size_ == 0) return 0.0;
  return std::accumulate(window_lengths_.begin(), window_lengths_.begin() + window_size_, 0.0) /
         window_size_;
}

}  // namespace mtac::rl
