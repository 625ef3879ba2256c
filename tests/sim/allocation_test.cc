// Heap allocations in the step loop. Every allocation of this test binary (operator new, Eigen's
// buffers, Simbody's temporaries: all end in malloc, calloc or realloc) goes through the counting
// entry points below; glibc's own do the work.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "core/thread_pool.h"
#include "sim/implicit_contact.h"
#include "sim/terrain_surface.h"
#include "sim_test_util.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" void* __libc_malloc(size_t size);
extern "C" void* __libc_calloc(size_t count, size_t size);
extern "C" void* __libc_realloc(void* p, size_t size);
extern "C" void* malloc(size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
extern "C" void* calloc(size_t count, size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* p, size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}

namespace mtac::sim {
namespace {

TEST_CASE("the contact solve and the thread pool allocate nothing", "[sim]") {
  ContactConfig contact;
  ContactProblem p;
  p.num_points = 4;
  p.A = ContactMatrix::Identity(12, 12) * 2.0;
  p.A(0, 3) = p.A(3, 0) = 0.5;
  p.v_free = ContactVector::Constant(12, -0.1);
  for (int i = 0; i < 4; ++i) {
    p.normal_G[i] = Vec3::UnitZ();
    p.penetration_m[i] = 1e-3 * (i + 1);
  }
  ContactVector F(12);
  ThreadPool pool(2);
  std::atomic<int> calls{0};
  auto job = [&](int) { calls.fetch_add(1); };
  pool.ParallelFor(pool.num_threads(), job);
  const long before = g_allocations.load();
  for (int k = 0; k < 10; ++k) {
    SolveImplicitContact(p, contact, 0.8, 0.005, F);
    SolveImplicitContactCholesky(p, contact, 0.8, 0.005, F);
    pool.ParallelFor(pool.num_threads(), job);
  }
  CHECK(g_allocations.load() - before == 0);
  CHECK(calls.load() == 22);
  CHECK(F(2) > 0.0);  // the first point pushes
}

TEST_CASE("sphere queries of the trimesh surface allocate nothing", "[sim]") {
  // A stair pyramid with bumps: walls, edges, corners and centres under the surface.
  const auto field = test::MakeField(61, 61, 0.1, [](double x, double y) {
    return 0.15 * std::floor(std::max(std::abs(x), std::abs(y)) / 0.3) +
           0.03 * std::sin(7.0 * x) * std::cos(5.0 * y);
  });
  const TerrainSurface surface(field, ContactConfig{}, 0.1);
  SphereContacts out;
  int touches = 0;
  const long before = g_allocations.load();
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) {
      const Vec3 c(-2.0 + 0.02 * i, -2.0 + 0.013 * j, 0.0);
      const double h = terrain::HeightAt(field, c.x(), c.y());
      for (double dz : {-0.02, 0.01, 0.05})
        touches += surface.Touch(Vec3(c.x(), c.y(), h + dz), 0.03, out);
    }
  CHECK(g_allocations.load() - before == 0);
  CHECK(touches > 40000);
}

TEST_CASE("capsule queries of the trimesh surface allocate nothing", "[sim]") {
  const auto field = test::MakeField(61, 61, 0.1, [](double x, double y) {
    return 0.15 * std::floor(std::max(std::abs(x), std::abs(y)) / 0.3) +
           0.03 * std::sin(7.0 * x) * std::cos(5.0 * y);
  });
  const TerrainSurface surface(field, ContactConfig{}, 0.1);
  CapsuleContacts out;
  int touches = 0;
  const long before = g_allocations.load();
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) {
      const Vec3 a(-2.0 + 0.04 * i, -2.0 + 0.026 * j, 0.0);
      const double h = terrain::HeightAt(field, a.x(), a.y());
      const Vec3 axis(0.12 * std::cos(0.3 * j), 0.12 * std::sin(0.3 * j), 0.1 * std::sin(0.7 * i));
      for (double dz : {-0.01, 0.01, 0.03})
        touches += surface.TouchCapsule(Vec3(a.x(), a.y(), h + dz),
                                        Vec3(a.x(), a.y(), h + dz) + axis, 0.0175, out);
    }
  CHECK(g_allocations.load() - before == 0);
  CHECK(touches > 10000);
}

// Simbody's operators allocate internal temporaries (measured: realize none, the residual-force
// operator 10, each multiplyByMInv 6); mtac's part of the step does not. Standing on four feet
// with the Delassus refresh every 4th step: 34 per physics step with the LU method (M^-1 by
// Simbody for the free acceleration and every operator column), 16 with the Cholesky method
// (Simbody's M^-1 for the free acceleration only; the operator from mtac's factorised mass
// matrix). Any allocation of mtac's in the step would change these counts.
constexpr long kAllocationsPer20StepsLu = 20 * 34, kAllocationsPer20StepsCholesky = 20 * 16;

TEST_CASE("stepping a batch allocates only inside Simbody, a fixed amount per step", "[sim]") {
  for (const char* solve : {"cholesky", "lu"}) {
    SimConfig config;
    config.contact.method.implicit_solve = solve;
    const auto model = test::AnymalModel(config);
    const auto field = test::FlatField();
    RobotBatch batch(model, &field, 1, 1);
    for (int k = 0; k < 50; ++k) batch.Step();  // standing: four feet in contact
    long counts[2];
    for (long& count : counts) {
      const long before = g_allocations.load();
      batch.StepPhysics(20);
      count = g_allocations.load() - before;
    }
    INFO("implicit_solve " << solve);
    CHECK(counts[0] == counts[1]);  // no growth over time
    WARN("heap allocations in 20 physics steps (inside Simbody), " << solve << ": " << counts[0]);
    CHECK(counts[0] ==
          (std::string(solve) == "lu" ? kAllocationsPer20StepsLu : kAllocationsPer20StepsCholesky));
  }
}

}  // namespace
}  // namespace mtac::sim
