#include "cli/report_command.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/output_lock.h"
#include "core/provenance.h"
#include "core/sha256.h"
#include "stages/report_stage.h"
#include "view/web_assets.h"

namespace mtac::cli {
namespace {

constexpr int kReportStageVersion = 3;  // 2: high-level training curves; 3: replays, filmstrips

namespace stamp_file {

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace stamp_file
}  // namespace

void AddReportCommand(CLI::App& app) {
  auto o = std::make_shared<stages::ReportOptions>();
  CLI::App* command = app.add_subcommand(
      "report",
      "Comparison tables (Markdown, LaTeX, CSV), figures and a README from an evaluation file");
  command->add_option("--in", o->in, "Evaluation file (artifacts/eval/NAME.h5)")->required();
  command->add_option("--out", o->out, "Report folder (reports/NAME/)")->required();
  command->add_option("--paper", o->paper, "The paper's reported completion rates")
      ->capture_default_str();
  command
      ->add_option("--profiles", o->profiles_dir,
                   "Profile folder, to name the training profile of each policy")
      ->capture_default_str();
  command->add_option("--conclusion", o->conclusion,
                      "Markdown written for the reader, put at the top of the README as its "
                      "\"Conclusion\" (experiments/NAME/conclusion.md)");
  command->add_option("--sim-to-sim", o->sim_to_sim,
                      "The same sweep evaluated in MuJoCo (mtac evaluate --engine mujoco): adds "
                      "the sim-to-sim table");
  command->add_option("--tracking", o->tracking,
                      "mtac play files of one policy in both engines (repeatable): the "
                      "sim-to-sim tracking table");
  auto force = std::make_shared<bool>(false);
  command->add_flag("--force", *force, "Rewrite the report even when it is up to date");
  command->callback([o, force] {
    // Stage skipping: the report folder records the fingerprint of what it was made from (the
    // evaluation file's fingerprint, the paper's numbers, the report stage version).
    // Inputs are fingerprinted only once they exist (a missing one is RunReport's one-line
    // error, "FILE: file not found", not a hashing error).
    const OutputLock lock(o->out);
    const std::filesystem::path stamp = o->out / ".fingerprint";
    const auto fingerprint = [&] {
      // The conclusion joins the fingerprint only when given, so reports without one keep theirs.
      const std::string conclusion =
          o->conclusion.empty() ? "" : "conclusion " + Sha256File(o->conclusion) + "\n";
      // So do the sim-to-sim inputs.
      std::string sim_to_sim =
          o->sim_to_sim.empty() ? "" : "sim-to-sim " + InputFingerprint(o->sim_to_sim) + "\n";
      for (const auto& f : o->tracking) sim_to_sim += "tracking " + InputFingerprint(f) + "\n";
      return Sha256Hex("report " + std::to_string(kReportStageVersion) + "\n" +
                       InputFingerprint(o->in) + "\n" + Sha256File(o->paper) + "\n" + conclusion +
                       sim_to_sim);
    };
    // The replay pages are not committed (docs/report.md, "Replays"): a report that is up to
    // date but for missing pages gets those pages back and nothing else, so that its committed
    // README, tables and figures stay byte for byte; without three.js it is made again, which
    // drops the links.
    const auto replays_present = [&] {
      const std::string readme = stamp_file::ReadAll(o->out / "README.md");
      for (size_t at = readme.find("](replays/"); at != std::string::npos;
           at = readme.find("](replays/", at + 1)) {
        const size_t end = readme.find(')', at);
        if (end == std::string::npos ||
            !std::filesystem::exists(o->out / readme.substr(at + 2, end - at - 2)))
          return false;
      }
      return true;
    };
    const bool current =
        !*force && std::filesystem::is_regular_file(o->in) &&
        std::filesystem::is_regular_file(o->paper) &&
        (o->conclusion.empty() || std::filesystem::is_regular_file(o->conclusion)) &&
        (o->sim_to_sim.empty() || std::filesystem::is_regular_file(o->sim_to_sim)) &&
        std::all_of(o->tracking.begin(), o->tracking.end(),
                    [](const auto& f) { return std::filesystem::is_regular_file(f); }) &&
        std::filesystem::exists(o->out / "README.md") && std::filesystem::exists(stamp) &&
        stamp_file::ReadAll(stamp) == fingerprint();
    bool present = current && replays_present();
    if (current && !present && view::HaveThreeJs()) {
      const auto pages = stages::RestoreReplays(*o);
      present = replays_present();
      if (present) {
        std::printf("report: %s is up to date; wrote its %zu missing replay pages\n",
                    o->out.c_str(), pages.size());
        return;
      }
    }
    if (present) {
      std::printf("report: %s is up to date\n", o->out.c_str());
      return;
    }
    std::filesystem::remove(stamp);  // a failed run must not leave a stamp beside mixed files
    const auto s = stages::RunReport(*o);
    WriteFileAtomic(stamp, fingerprint());
    std::printf("report: %lld trials in %lld cells; wrote %zu files to %s (see %s)\n",
                static_cast<long long>(s.num_trials), static_cast<long long>(s.num_cells),
                s.files.size(), o->out.c_str(), (o->out / "README.md").c_str());
    for (const auto& note : s.notes) std::printf("report: note: %s\n", note.c_str());
  });
}

}  // namespace mtac::cli
