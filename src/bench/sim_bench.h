#pragma once
// `mtac bench sim [--threads N] [--json]`: speed and accuracy of the quadruped simulator.
//
// Fixed, seeded workload: ANYmal C (configs/robots/anymal_c.urdf, default sim config: 5 ms
// physics steps, decimation 4), robots dropped at the default pose on a grid of spawn points,
// random PD targets around the standing pose (a ~ U(-0.5, 0.5), new every 20 ms control step),
// on flat ground, bumpy terrain (i.i.d. vertex heights U(0, 5 cm) at 0.1 m) and a stair pyramid,
// all on the trimesh surface, each with three contact methods (contact.method): capsules as
// capsules with the Cholesky solve (the default), capsules with the LU solve, and sampled spheres
// with the LU solve (the legacy method).
// For 1 thread and for N threads (default: all cores) it prints microseconds per physics step
// and per 20 ms control step (per robot on one core), simulated seconds per wall second (all
// robots together), the speed-up, and the peak resident memory per robot. It also measures the
// accuracy of the implicit contact at 2 and 5 ms against an explicit 0.1 ms reference run of the
// same contact law (RMS of base height and of per-foot vertical force). About 20 s.
// `--mujoco` adds MuJoCo's timings (the sim-to-sim engine, evaluation only).

#include <string>

namespace mtac::bench {

struct SimBenchOptions {
  int threads = 0;       // the multi-threaded measurement uses this many threads (0 = all cores)
  bool json = false;     // print one JSON object instead of a table
  int num_robots = 128;  // robots per timing run
  double sim_seconds = 2.0;  // simulated time per timing run (after 0.2 s of settling)
  std::string urdf = "configs/robots/anymal_c.urdf";  // relative to the working directory
  // Also time MuJoCo (mjsim/mujoco_physics.h) on each terrain, right after Simbody on the same
  // terrain and collision surface ("mujoco" in the contact column).
  bool mujoco = false;
};

// Runs the benchmark and prints the result on stdout; returns the process exit status (0).
int RunSimBench(const SimBenchOptions& options);

}  // namespace mtac::bench
