#pragma once
// The provenance header of a training stage's output (train-expert, train-high): the stage's
// `base` header (schema, stage, versions, config, seed, inputs) completed with the identity (the
// config without its train.* budget, so that a finished run can be extended by resuming it), the
// completeness, the iterations done and the math libraries (sim/math_environment.h).

#include <cstdint>

#include "core/config.h"
#include "core/provenance.h"
#include "sim/math_environment.h"

namespace mtac::policy {

template <class Config>
ArtifactHeader TrainingHeader(ArtifactHeader base, const Config& config, bool complete,
                              int64_t iteration) {
  Config identity = config;
  identity.train = {};
  base.identity_yaml = config::ToYaml(identity);
  base.complete = complete;
  base.progress = iteration;
  sim::StampMathEnvironment(base);
  return base;
}

}  // namespace mtac::policy
