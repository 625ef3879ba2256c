#include "rl/episode_stats.h"

#include <algorithm>
#include <numeric>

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
