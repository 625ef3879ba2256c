#include "report/sim_to_sim.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "eval/cell_key.h"
#include "eval/sign_test.h"
#include "report/report_text.h"

namespace mtac::report {
namespace {

std::string Count(const Cell& c) {
  return std::to_string(c.successes) + " / " + std::to_string(c.trials()) + " " +
         IntervalText(c.interval);
}

// Two-sided 95 % quantile of Student's t with `df` degrees of freedom (1.96 beyond 30).
double StudentT95(int64_t df) {
  static const double kT[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                              2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                              2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                              2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  return df >= 1 && df <= 30 ? kT[df - 1] : 1.96;
}

// "0.168 +- 0.012"; without the interval when there is one episode, or when every episode ran
// the same trajectory (play's episodes differ only where something random does).
std::string MeanAndHalfWidth(const TrackingRun& run) {
  const auto [lo, hi] =
      std::minmax_element(run.episode_vx_error_mps.begin(), run.episode_vx_error_mps.end());
  const bool identical = lo != run.episode_vx_error_mps.end() && *hi - *lo < 1e-12;
  return Format("%.3f", run.mean_abs_vx_error_mps) +
         (std::isnan(run.vx_error_half_width_mps) ? ""
          : identical                             ? " (episodes identical)"
                      : " +- " + Format("%.3f", run.vx_error_half_width_mps));
}

std::string Difficulty(double scale) { return std::isnan(scale) ? "held-out" : Percent(scale); }

}  // namespace

std::string EvaluationEngine(const Evaluation& e) {
  // Only the one key: the rest of an older sweep config need not load with today's schema.
  try {
    const YAML::Node root = YAML::Load(e.provenance.config_yaml);
    if (!root.IsMap() || !root["trial"] || !root["trial"].IsMap() || !root["trial"]["engine"])
      return "simbody";
    return root["trial"]["engine"].as<std::string>();
  } catch (const YAML::Exception& error) {
    throw Error(e.path.string() + ": config_yaml: " + error.what());
  }
}

TrackingRun ReadTrackingRun(const std::filesystem::path& path) {
  const h5::Reader r = h5::Reader::OpenArtifact(path, "mtac.rollout", 1);
  TrackingRun run;
  run.path = path;
  const Provenance p = ReadProvenance(r);
  ThrowUnless(!p.input_paths.empty(), path.string() + ": no policy among its recorded inputs");
  run.policy_file = p.input_paths[0];
  // Play files from before the engine attribute were Simbody runs.
  run.engine = r.HasAttribute("/", "engine") ? r.GetStringAttribute("/", "engine") : "simbody";
  const std::vector<double> command = r.GetDoublesAttribute("/", "command");
  ThrowUnless(command.size() == 3, path.string() + ": attribute command: expected 3 values");
  run.command_vx_mps = command[0];
  run.duration_s = r.GetDoubleAttribute("/", "duration_s");
  const auto fell = r.ReadArray<uint8_t>("/summary/fell").data;
  run.num_episodes = static_cast<int64_t>(fell.size());
  run.num_falls = std::count(fell.begin(), fell.end(), uint8_t{1});
  run.mean_abs_vx_error_mps = r.ReadScalar<double>("/summary/mean_abs_vx_error_mps");
  run.mean_lin_vel_error_mps = r.ReadScalar<double>("/summary/mean_lin_vel_error_mps");
  // Per episode, from the rollout: time x episode (x 3).
  const auto alive = r.ReadArray<uint8_t>("/rollout/alive");
  const auto v = r.ReadArray<double>("/rollout/v_GB_B");
  const auto cmd = r.ReadArray<double>("/rollout/command");
  const size_t n = static_cast<size_t>(run.num_episodes);
  ThrowUnless(alive.dims.size() == 2 && alive.dims[1] == n &&
                  v.data.size() == 3 * alive.data.size() && cmd.data.size() == v.data.size(),
              path.string() + ": /rollout/alive, v_GB_B and command do not match /summary/fell");
  const size_t steps = alive.dims[0];
  double sum = 0.0, sum2 = 0.0;
  for (size_t e = 0; e < n; ++e) {
    double total = 0.0;
    int64_t live = 0;
    for (size_t t = 0; t < steps; ++t) {
      if (!alive.data[t * n + e]) continue;
      total += std::abs(v.data[3 * (t * n + e)] - cmd.data[3 * (t * n + e)]);
      ++live;
    }
    const double mean = live > 0 ? total / static_cast<double>(live) : std::nan("");
    run.episode_vx_error_mps.push_back(mean);
    sum += mean;
    sum2 += mean * mean;
  }
  const double m = sum / static_cast<double>(n);
  run.vx_error_half_width_mps =
      n < 2 ? std::nan("")
            : StudentT95(static_cast<int64_t>(n) - 1) *
                  std::sqrt(std::max(0.0, (sum2 - n * m * m) / static_cast<double>(n - 1)) /
                            static_cast<double>(n));
  return run;
}

SimToSim CompareEngines(const Evaluation& simbody, const std::vector<Cell>& simbody_cells,
                        const Evaluation& mujoco, const std::vector<TrackingRun>& tracking) {
  const auto expect_engine = [](const Evaluation& e, const std::string& engine) {
    const std::string got = EvaluationEngine(e);
    ThrowUnless(got == engine, e.path.string() + ": its trials ran in " + got + "; expected " +
                                   engine + " for the sim-to-sim table");
  };
  expect_engine(simbody, "simbody");
  expect_engine(mujoco, "mujoco");
  ThrowUnless(simbody.name == mujoco.name && simbody.provenance.seed == mujoco.provenance.seed,
              mujoco.path.string() + ": sweep " + mujoco.name + " (seed " +
                  std::to_string(mujoco.provenance.seed) + "), expected the same sweep as " +
                  simbody.path.string() + " (" + simbody.name + ", seed " +
                  std::to_string(simbody.provenance.seed) + ")");
  const std::vector<Cell> mujoco_cells = GroupCells(mujoco);
  SimToSim s;
  Table& t = s.completion;
  t.header = {"policy", "terrain",      "difficulty",  "Vel. (m/s)", "Simbody",  "MuJoCo",
              "pairs",  "Simbody only", "MuJoCo only", "p (sign)",   "intervals"};
  t.align = {Align::kLeft,  Align::kLeft,  Align::kRight, Align::kRight, Align::kLeft, Align::kLeft,
             Align::kRight, Align::kRight, Align::kRight, Align::kRight, Align::kLeft};
  for (const Cell& a : simbody_cells) {
    const std::string& name = simbody.policies[a.policy].name;
    const Cell* b = nullptr;
    for (const Cell& c : mujoco_cells)
      if (mujoco.policies[c.policy].name == name &&
          eval::SameCell(c.terrain_type, c.difficulty_scale, c.velocity_mps, a.terrain_type,
                         a.difficulty_scale, a.velocity_mps))
        b = &c;
    if (!b) continue;
    std::map<int32_t, size_t> b_row;  // by trial index
    for (size_t row : b->rows) b_row[mujoco.trials.trial[row]] = row;
    int64_t pairs = 0, a_only = 0, b_only = 0;
    for (size_t row : a.rows) {
      const auto it = b_row.find(simbody.trials.trial[row]);
      if (it == b_row.end()) continue;
      ThrowUnless(simbody.trials.course_name[row] == mujoco.trials.course_name[it->second] &&
                      simbody.trials.policy_file[row] == mujoco.trials.policy_file[it->second],
                  mujoco.path.string() + ": trial " + std::to_string(simbody.trials.trial[row]) +
                      " of " + name + " on " + a.terrain_type +
                      " ran another course or policy file than in " + simbody.path.string());
      ++pairs;
      const bool ok_a = simbody.trials.success[row] != 0,
                 ok_b = mujoco.trials.success[it->second] != 0;
      a_only += ok_a && !ok_b;
      b_only += !ok_a && ok_b;
    }
    const bool apart = a.interval.lower > b->interval.upper || b->interval.lower > a.interval.upper;
    // The paper's label and the file: "MTAC (stairs.h5)".
    const std::string label =
        simbody.policies[a.policy].label + " (" +
        std::filesystem::path(simbody.trials.policy_file[a.rows.front()]).filename().string() + ")";
    t.AddRow({label, a.terrain_type == "test_map" ? "test map" : a.terrain_type,
              Difficulty(a.difficulty_scale), Format("%.2f", a.velocity_mps), Count(a), Count(*b),
              std::to_string(pairs), std::to_string(a_only), std::to_string(b_only),
              Format("%.3g", eval::SignTestPValue(a_only, b_only)), apart ? "apart" : "overlap"});
    ++s.cells;
    if (apart)
      s.apart.push_back(a.terrain_type + " " + Difficulty(a.difficulty_scale) + " " +
                        Format("%.2f", a.velocity_mps) + " m/s, " + label + ": " +
                        std::to_string(a.successes) + "/" + std::to_string(a.trials()) +
                        " in Simbody, " + std::to_string(b->successes) + "/" +
                        std::to_string(b->trials()) + " in MuJoCo");
  }
  ThrowUnless(s.cells > 0,
              mujoco.path.string() + ": no cell in common with " + simbody.path.string());

  Table& k = s.tracking;
  k.header = {"policy",
              "command v_x (m/s)",
              "episodes x s",
              "Simbody |v_x error| (m/s)",
              "MuJoCo |v_x error| (m/s)",
              "Simbody |v_xy error| (m/s)",
              "MuJoCo |v_xy error| (m/s)",
              "falls (Simbody, MuJoCo)"};
  k.align = {Align::kLeft,  Align::kRight, Align::kRight, Align::kRight,
             Align::kRight, Align::kRight, Align::kRight, Align::kRight};
  std::map<std::tuple<std::string, double>, std::pair<const TrackingRun*, const TrackingRun*>> runs;
  std::vector<std::tuple<std::string, double>> order;
  for (const TrackingRun& run : tracking) {
    ThrowUnless(run.engine == "simbody" || run.engine == "mujoco",
                run.path.string() + ": engine '" + run.engine + "', expected simbody or mujoco");
    const auto key = std::make_tuple(run.policy_file, run.command_vx_mps);
    if (!runs.count(key)) order.push_back(key);
    auto& slot = run.engine == "simbody" ? runs[key].first : runs[key].second;
    ThrowUnless(slot == nullptr, run.path.string() + ": a second " + run.engine + " run of " +
                                     run.policy_file + " at this command");
    slot = &run;
  }
  for (const auto& key : order) {
    const auto [a, b] = runs[key];
    if (!a || !b)
      throw Error((a ? a : b)->path.string() + ": no " + (a ? "mujoco" : "simbody") +
                  " run of the same policy and command to compare with");
    k.AddRow({std::get<0>(key), Format("%.2f", std::get<1>(key)),
              std::to_string(a->num_episodes) + " x " + Format("%g", a->duration_s),
              MeanAndHalfWidth(*a), MeanAndHalfWidth(*b), Format("%.3f", a->mean_lin_vel_error_mps),
              Format("%.3f", b->mean_lin_vel_error_mps),
              std::to_string(a->num_falls) + ", " + std::to_string(b->num_falls)});
  }
  return s;
}

std::string SimToSimSection(const SimToSim& s, const std::filesystem::path& mujoco_file) {
  std::ostringstream o;
  o << "## Sim-to-sim: Simbody and MuJoCo\n\n"
    << "The same trials (same sweep, courses and starts) run in MuJoCo 2.2.2 (`"
    << mujoco_file.string()
    << "`, `mtac evaluate --engine mujoco`): the same robot, PD law, torque limits, control "
       "period and physics step, the terrain as a 1 cm height field sampled from the same "
       "collision mesh (docs/simulation.md, \"MuJoCo\"). The policies were trained in Simbody "
       "only. \"Simbody only\" / \"MuJoCo only\" count the paired trials finished in one engine "
       "and not the other; p is the exact sign test on them; \"intervals\" says whether the two "
       "95 % Wilson intervals are apart.\n\n"
    << ToMarkdown(s.completion) << "\n";
  if (s.apart.empty()) {
    o << "In all " << s.cells << " cells the two engines' intervals overlap.\n\n";
  } else {
    o << "Cells whose intervals are apart (" << s.apart.size() << " of " << s.cells
      << "; explained in docs/findings.md, \"Sim-to-sim\"):\n\n";
    for (const auto& line : s.apart) o << "- " << line << "\n";
    o << "\n";
  }
  if (!s.tracking.rows.empty())
    o << "### Velocity tracking on flat ground (`mtac play`)\n\n"
      << "Mean over the live control steps of every episode (a fall ends an episode's steps); "
         "+- the half width of the 95 % t interval over the episodes' own means. Play's episodes "
         "start alike and no noise is added, so they are identical copies in each engine: the "
         "difference between the engines is the finding, not its interval.\n\n"
      << ToMarkdown(s.tracking) << "\n";
  return o.str();
}

}  // namespace mtac::report
