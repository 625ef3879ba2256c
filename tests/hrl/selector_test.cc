// The high-level action decoding (argmax picks the highest confidence, blend's softmax weights,
// duration bounds and quantisation) and the expert mixing.

#include "hrl/selector.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mtac::hrl;

namespace {

ControllerConfig Config(const std::string& selector, double d_min_s, double d_max_s) {
  ControllerConfig c;
  c.selector = selector;
  c.d_min_s = d_min_s;
  c.d_max_s = d_max_s;
  return c;
}

}  // namespace

TEST_CASE("argmax picks the expert of highest confidence with one-hot weights", "[hrl][selector]") {
  const ControllerConfig c = Config("argmax", 0.2, 1.0);
  CHECK(NumHighLevelActions(c, 3) == 4);
  Decision d;
  const float action[] = {0.1f, 0.7f, -2.0f, 0.0f};
  DecodeDecision(c, action, 3, 0.02, d);
  CHECK(d.expert == 1);
  CHECK(d.weights == std::vector<float>{0.0f, 1.0f, 0.0f});
  CHECK(d.confidences == std::vector<float>{0.1f, 0.7f, -2.0f});
  const float tie[] = {0.5f, 0.5f, 0.5f, 0.0f};  // ties go to the lowest index
  DecodeDecision(c, tie, 3, 0.02, d);
  CHECK(d.expert == 0);
  const float wrong[] = {0.0f, 1.0f};
  CHECK_THROWS_WITH(DecodeDecision(c, wrong, 3, 0.02, d),
                    Catch::Contains("high-level action of size 2, expected 4"));
}

TEST_CASE("The duration maps into [d_min_s, d_max_s] in whole control steps", "[hrl][selector]") {
  const ControllerConfig c = Config("argmax", 0.2, 1.0);
  // sigmoid(0) = 1/2: d = 0.6 s = 30 steps of 20 ms.
  CHECK(DurationSteps(c, 0.0f, 0.02) == 30);
  // Saturated outputs reach the bounds: 10 and 50 steps.
  CHECK(DurationSteps(c, -50.0f, 0.02) == 10);
  CHECK(DurationSteps(c, 50.0f, 0.02) == 50);
  // Fixed duration: no duration output, always d_min_s.
  const ControllerConfig fixed = Config("argmax", 0.5, 0.5);
  CHECK(NumHighLevelActions(fixed, 3) == 3);
  CHECK(DurationSteps(fixed, 3.0f, 0.02) == 25);
  // A duration shorter than one step still lasts one step.
  CHECK(DurationSteps(Config("argmax", 0.001, 0.001), 0.0f, 0.02) == 1);
}

TEST_CASE("blend weights are the softmax of confidence / temperature", "[hrl][selector]") {
  ControllerConfig c = Config("blend", 0.2, 0.2);
  c.blend_temperature = 2.0;
  Decision d;
  const float action[] = {0.0f, 2.0f, std::log(3.0f) * 2.0f};
  DecodeDecision(c, action, 3, 0.02, d);
  // exp(a / 2) = 1, e, 3.
  const double z = 1.0 + std::exp(1.0) + 3.0;
  CHECK(d.weights[0] == Approx(1.0 / z));
  CHECK(d.weights[1] == Approx(std::exp(1.0) / z));
  CHECK(d.weights[2] == Approx(3.0 / z));
  CHECK(d.expert == 2);
}

TEST_CASE("Mixing with one-hot weights returns that expert's action exactly", "[hrl][selector]") {
  const float a[] = {0.1f, -0.3f, 0.7f}, b[] = {1.5f, 2.5f, -4.0f};
  const float* rows[] = {a, b};
  float out[3];
  const float one_hot[] = {0.0f, 1.0f};
  MixExpertActions(one_hot, rows, 3, out);
  CHECK(std::vector<float>(out, out + 3) == std::vector<float>(b, b + 3));
  // A blend with saturated confidences gives exactly one-hot weights, hence the expert itself.
  Decision d;
  const float saturated[] = {100.0f, -100.0f};
  DecodeDecision(Config("blend", 0.2, 0.2), saturated, 2, 0.02, d);
  MixExpertActions(d.weights, rows, 3, out);
  CHECK(std::vector<float>(out, out + 3) == std::vector<float>(a, a + 3));
  // Half and half: the mean.
  const float half[] = {0.5f, 0.5f};
  MixExpertActions(half, rows, 3, out);
  CHECK(out[0] == Approx(0.8f));
  CHECK(out[2] == Approx(-1.65f));
}

TEST_CASE("Selector configs are validated", "[hrl][selector]") {
  CHECK(Config("categorical", 0.2, 1.0).Validate().empty());
  CHECK_THAT(Config("argmax", 1.0, 0.2).Validate(), Catch::Contains("d_max_s"));
  CHECK(Config("blend", 0.2, 1.0).Validate().empty());
}
