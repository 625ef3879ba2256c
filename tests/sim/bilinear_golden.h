// The scenario of the bilinear bit-identity test (bilinear_golden_test.cc).
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/rng.h"
#include "sim/robot_batch.h"

namespace golden {

// A 6 x 6 m field of 0.1 m cells: stair pyramid steps of 0.15 m (0.3 m treads) over 3 cm bumps.
inline mtac::terrain::Heightfield StairsOverBumps() {
  mtac::terrain::Heightfield f;
  f.nx = f.ny = 61;
  f.cell_size_m = 0.1;
  f.origin_x_m = f.origin_y_m = -3.0;
  f.height_m.resize(61 * 61);
  for (int ix = 0; ix < 61; ++ix)
    for (int iy = 0; iy < 61; ++iy) {
      const int ring = std::max(std::abs(ix - 30), std::abs(iy - 30)) / 3;
      f.at(ix, iy) = static_cast<float>(0.15 * (10 - ring) + 0.01 * ((ix * 7 + iy * 13) % 4));
    }
  return f;
}

// FNV-1a over the bytes of every robot's q and u after 50 control steps of random actions.
inline uint64_t TrajectoryHash(std::shared_ptr<const mtac::sim::RobotModel> model) {
  const auto field = StairsOverBumps();
  mtac::sim::RobotBatch batch(model, &field, 4, 1);
  for (int i = 0; i < 4; ++i) {
    mtac::Rng rng = mtac::MakeRng(11, "bilinear-golden", i);
    mtac::sim::InitialState s;
    s.p_GB_G = mtac::sim::Vec3(rng.Uniform(-1.5, 1.5), rng.Uniform(-1.5, 1.5), 2.2);
    s.v_GB_G = mtac::sim::Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), 0);
    batch.SetInitialState(i, s);
  }
  std::vector<double> action(12);
  for (int step = 0; step < 50; ++step) {
    for (int i = 0; i < 4; ++i) {
      mtac::Rng rng = mtac::MakeRng(11, "bilinear-golden-actions", step * 4 + i);
      for (double& a : action) a = rng.Uniform(-1, 1);
      batch.SetAction(i, action.data());
    }
    batch.Step();
  }
  uint64_t h = 1469598103934665603ull;
  for (int i = 0; i < 4; ++i)
    for (const auto* v : {&batch.data(i).q, &batch.data(i).u})
      for (double x : *v) {
        unsigned char b[8];
        std::memcpy(b, &x, 8);
        for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
      }
  return h;
}

}  // namespace golden
