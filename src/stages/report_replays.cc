#include "stages/report_replays.h"

#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"
#include "view/headless_browser.h"
#include "view/replay.h"
#include "view/replay_page.h"
#include "view/web_assets.h"

namespace mtac::stages {
namespace {

constexpr int kFilmstripFrames = 6;
constexpr int kFilmstripWidth = 1500, kFilmstripHeight = 260;

}  // namespace

report::ReplayPlan WriteReplayMedia(const std::filesystem::path& evaluation,
                                    const std::filesystem::path& out,
                                    const report::ReplayPlan& plan,
                                    std::vector<std::filesystem::path>& files,
                                    std::vector<std::string>& notes) {
  report::ReplayPlan written;
  if (!view::HaveThreeJs()) {
    notes.push_back(
        "replays and filmstrips skipped: mtac was built without three.js "
        "(scripts/install_web_deps.sh, then rebuild)");
    return written;
  }
  std::filesystem::create_directories(out / "replays");
  const auto write_page = [&](int64_t trial, const std::string& relative) {
    WriteFileAtomic(out / relative,
                    view::ReplayPage(view::ReadEvaluationReplay(evaluation, trial)));
    files.push_back(out / relative);
  };
  for (const report::ReplayLink& link : plan.replays) {
    try {
      write_page(link.trial, link.file);
      written.replays.push_back(link);
    } catch (const Error& error) {
      notes.push_back("replay " + link.file + " failed: " + error.what());
    }
  }
  if (!view::HaveChromium()) {
    notes.push_back("filmstrips skipped: no chromium on PATH (scripts/install_deps.sh)");
    return written;
  }
  for (const report::FilmstripPlan& f : plan.filmstrips) {
    try {
      bool have_page = false;
      for (const report::ReplayLink& link : written.replays) have_page |= link.file == f.page;
      if (!have_page) write_page(f.trial, f.page);
      char fragment[128];
      std::snprintf(fragment, sizeof(fragment), "filmstrip=%d&from=%.3f&to=%.3f", kFilmstripFrames,
                    f.from_s, f.to_s);
      view::Screenshot(out / f.page, fragment, kFilmstripWidth, kFilmstripHeight, out / f.png);
      files.push_back(out / f.png);
      written.filmstrips.push_back(f);
    } catch (const Error& error) {
      notes.push_back("filmstrip " + f.png + " failed: " + error.what());
    }
  }
  return written;
}

}  // namespace mtac::stages
