// The diagonal Gaussian: closed-form values, rsl_rl's KL, and the log-probability gradient against
// central finite differences.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "rl/gaussian.h"

namespace mtac::rl {
namespace {

TEST_CASE("Gaussian log-probability, entropy and rsl_rl's KL", "[gaussian]") {
  const float a[2] = {0.5f, -1.0f}, mean[2] = {0.0f, 0.0f}, std[2] = {1.0f, 2.0f};
  const double half_log_2pi = 0.5 * std::log(2 * std::numbers::pi);
  CHECK(GaussianLogProb(a, mean, std, 2) ==
        Approx(-0.125 - half_log_2pi + (-1.0 / 8 - std::log(2.0) - half_log_2pi)));
  CHECK(GaussianEntropy(std, 2) == Approx(2 * (0.5 + half_log_2pi) + std::log(2.0)));
  // KL between identical Gaussians is sum ln(1 + 1e-5) (rsl_rl's offset), about 1e-5 per dim.
  CHECK(GaussianKl(mean, std, mean, std, 2) == Approx(2 * std::log(1 + 1e-5)));
  // Hand value: old N(0, 1), new N(0.5, 2) in one dimension.
  const float m_old = 0, s_old = 1, m_new = 0.5f, s_new = 2;
  CHECK(GaussianKl(&m_old, &s_old, &m_new, &s_new, 1) ==
        Approx(std::log(2 + 1e-5) + (1 + 0.25) / 8 - 0.5));
}

TEST_CASE("Gaussian log-probability gradient matches finite differences", "[gaussian]") {
  const int n = 3;
  const std::vector<float> action = {0.3f, -1.2f, 2.3f};
  std::vector<float> mean = {0.1f, 0.4f, 1.1f};
  std::vector<float> std = {0.7f, 1.3f, 0.9f};
  std::vector<float> d_mean(n, 0.0f);
  std::vector<double> d_std(n, 0.0);
  const double scale = 0.75;
  AddGaussianLogProbGradient(action.data(), mean.data(), std.data(), n, scale, d_mean.data(),
                             d_std.data());
  // Finite differences on float inputs divide by the step actually represented.
  auto numeric = [&](std::vector<float>& x, int j) {
    const float saved = x[j];
    const float plus = saved + 1e-3f, minus = saved - 1e-3f;
    x[j] = plus;
    const double f_plus = GaussianLogProb(action.data(), mean.data(), std.data(), n);
    x[j] = minus;
    const double f_minus = GaussianLogProb(action.data(), mean.data(), std.data(), n);
    x[j] = saved;
    return scale * (f_plus - f_minus) / (static_cast<double>(plus) - minus);
  };
  for (int j = 0; j < n; ++j) {
    CHECK(d_mean[j] == Approx(numeric(mean, j)).epsilon(1e-4));
    CHECK(d_std[j] == Approx(numeric(std, j)).epsilon(1e-4));
  }
}

TEST_CASE("GaussianBatchTerms equals the per-sample formulas", "[gaussian]") {
  const int n = 3;
  const std::vector<float> action = {0.3f, -1.2f, 2.3f}, mean = {0.1f, 0.4f, 1.1f};
  const std::vector<float> mean_old = {0.0f, 0.5f, 1.0f};
  const std::vector<float> std = {0.7f, 1.3f, 0.9f}, std_old = {0.8f, 1.0f, 1.1f};
  GaussianBatchTerms terms(n);
  terms.Set(std.data(), std_old.data());
  CHECK(terms.LogProb(action.data(), mean.data()) ==
        Approx(GaussianLogProb(action.data(), mean.data(), std.data(), n)).epsilon(1e-12));
  CHECK(terms.Kl(mean_old.data(), mean.data()) ==
        Approx(GaussianKl(mean_old.data(), std_old.data(), mean.data(), std.data(), n))
            .epsilon(1e-12));
  std::vector<float> d_mean_a(n, 0.0f), d_mean_b(n, 0.0f);
  std::vector<double> d_std_a(n, 0.0), d_std_b(n, 0.0);
  terms.AddLogProbGradient(action.data(), mean.data(), 0.3, d_mean_a.data(), d_std_a.data());
  AddGaussianLogProbGradient(action.data(), mean.data(), std.data(), n, 0.3, d_mean_b.data(),
                             d_std_b.data());
  for (int j = 0; j < n; ++j) {
    CHECK(d_mean_a[j] == Approx(d_mean_b[j]).epsilon(1e-6));
    CHECK(d_std_a[j] == Approx(d_std_b[j]).epsilon(1e-12));
  }
}

}  // namespace
}  // namespace mtac::rl
