#include "hrl/high_level_observation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace mtac::hrl {
namespace {
constexpr int kBaseValues = 12;  // v_GB_B, w_GB_B, g_B, command
}

HighLevelObservation::HighLevelObservation(const ControllerConfig& config, int num_dofs,
                                           int low_observation_size, int num_experts, double dt_s)
    : config_(config), num_dofs_(num_dofs), num_experts_(num_experts) {
  ThrowUnless(low_observation_size >= kBaseValues + 2 * num_dofs,
              "high-level observation: the experts' observation has " +
                  std::to_string(low_observation_size) + " values, fewer than 12 + 2 x " +
                  std::to_string(num_dofs));
  size_ = kBaseValues + (config.observation == "compact_15" ? num_experts : 2 * num_dofs);
  if (config.observation == "paper_history") {
    // Whole numbers of rows and of control steps between rows, as configured.
    const auto whole = [](double ratio, const std::string& what) {
      const long n = std::lround(ratio);
      ThrowUnless(n >= 1 && std::abs(ratio - static_cast<double>(n)) < 1e-6,
                  "controller.history: " + what + " must be a whole number >= 1, got " +
                      std::to_string(ratio));
      return static_cast<int>(n);
    };
    num_history_samples_ =
        whole(config.history.duration_s / config.history.interval_s, "duration_s / interval_s");
    history_interval_steps_ =
        whole(config.history.interval_s / dt_s, "interval_s / the control period");

    size_ += num_history_samples_ * 2 * num_dofs;
  }
  if (config.height_samples) num_height_samples_ = config.height_grid_x * config.height_grid_y;
  size_ += num_height_samples_;
}

void HighLevelObservation::Build(std::span<const float> low, std::span<const float> history,
                                 int previous_expert, const Eigen::Vector3d& p_GB_G, double yaw_rad,
                                 const terrain::Heightfield* heightfield,
                                 std::span<float> out) const {
  int n = 0;
  for (int j = 0; j < kBaseValues; ++j) out[n++] = low[j];
  if (config_.observation == "compact_15") {
    for (int k = 0; k < num_experts_; ++k) out[n++] = k == previous_expert ? 1.0f : 0.0f;
  } else {
    for (int j = 0; j < 2 * num_dofs_; ++j) out[n++] = low[kBaseValues + j];
  }
  if (num_history_samples_ > 0) {
    const size_t values = static_cast<size_t>(num_history_samples_) * 2 * num_dofs_;
    ThrowUnless(history.size() == values, "high-level observation: expected " +
                                              std::to_string(values) + " history values, got " +
                                              std::to_string(history.size()));
    for (float v : history) out[n++] = v;
  }
  if (num_height_samples_ > 0) {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    const double y0 = -0.5 * (config_.height_grid_y - 1) * config_.height_spacing_m;
    for (int a = 0; a < config_.height_grid_x; ++a) {
      for (int b = 0; b < config_.height_grid_y; ++b) {
        const double x_Y = a * config_.height_spacing_m, y_Y = y0 + b * config_.height_spacing_m;
        const double x = p_GB_G.x() + c * x_Y - s * y_Y, y = p_GB_G.y() + s * x_Y + c * y_Y;
        const double h = heightfield ? terrain::HeightAt(*heightfield, x, y) : 0.0;
        out[n++] = static_cast<float>(std::clamp(p_GB_G.z() - 0.5 - h, -1.0, 1.0) * 5.0);
      }
    }
  }
}

}  // namespace mtac::hrl
