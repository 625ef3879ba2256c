#include "rl/gemm_rate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>

#include "core/rng.h"
#include "core/thread_pool.h"

namespace mtac::rl {

double MlpTrainingFlopsPerSample(const MlpShape& shape) {
  double flops = 0.0;
  for (int l = 0; l < shape.num_layers(); ++l) {
    const double products =
        static_cast<double>(shape.layer_input_size(l)) * shape.layer_output_size(l);
    flops += (l == 0 ? 4.0 : 6.0) * products;
  }
  return flops;
}

namespace {

double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// One thread's matrices for every layer of every network.
struct LayerMatrices {
  RowMatrix input, weight, output, d_output, d_weight, d_input;
};

std::vector<LayerMatrices> MakeMatrices(const std::vector<MlpShape>& shapes, int rows, Rng& rng) {
  std::vector<LayerMatrices> layers;
  auto fill = [&](int r, int c) {
    RowMatrix m(r, c);
    for (Eigen::Index i = 0; i < m.size(); ++i)
      m.data()[i] = static_cast<float>(rng.Uniform(-1, 1));
    return m;
  };
  for (const MlpShape& shape : shapes)
    for (int l = 0; l < shape.num_layers(); ++l) {
      const int in = shape.layer_input_size(l), out = shape.layer_output_size(l);
      layers.push_back({fill(rows, in), fill(in, out), fill(rows, out), fill(rows, out),
                        fill(in, out), l == 0 ? RowMatrix() : fill(rows, in)});
    }
  return layers;
}

void RunProducts(std::vector<LayerMatrices>& layers) {
  for (LayerMatrices& m : layers) {
    m.output.noalias() = m.input * m.weight;
    m.d_weight.noalias() += m.input.transpose() * m.d_output;
    if (m.d_input.size() > 0) m.d_input.noalias() = m.d_output * m.weight.transpose();
  }
}

}  // namespace

GemmRate MeasureMlpGemmRate(const std::vector<MlpShape>& shapes, int rows, int num_threads,
                            double min_seconds) {
  std::vector<std::vector<LayerMatrices>> per_thread;
  for (int t = 0; t < num_threads; ++t) {
    Rng rng = MakeRng(0, "gemm_rate", t);
    per_thread.push_back(MakeMatrices(shapes, rows, rng));
  }
  double flops_per_pass = 0.0;
  for (const MlpShape& shape : shapes) flops_per_pass += MlpTrainingFlopsPerSample(shape) * rows;
  ThreadPool pool(num_threads);
  using Clock = std::chrono::steady_clock;
  // Warm up and calibrate with one pass per thread.
  auto start = Clock::now();
  pool.ParallelFor(num_threads, [&](int t) { RunProducts(per_thread[t]); });
  const double once = std::chrono::duration<double>(Clock::now() - start).count();
  const int repetitions =
      std::max(1, static_cast<int>(std::ceil(min_seconds / std::max(once, 1e-6))));
  start = Clock::now();
  const double cpu_start = ProcessCpuSeconds();
  pool.ParallelFor(num_threads, [&](int t) {
    for (int r = 0; r < repetitions; ++r) RunProducts(per_thread[t]);
  });
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const double cpu_seconds = ProcessCpuSeconds() - cpu_start;
  const double flops = flops_per_pass * repetitions * num_threads;
  return {flops / seconds * 1e-9, flops / cpu_seconds * 1e-9};
}

}  // namespace mtac::rl
