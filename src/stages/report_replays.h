#pragma once
// The report's replays and filmstrips (report/replay_plan.h): replay pages under replays/ and
// filmstrip PNGs rendered by headless Chromium. What cannot be made (mtac built without three.js,
// no Chromium) becomes a note, not an error, and is left out of the README.

#include <filesystem>
#include <string>
#include <vector>

#include "report/replay_plan.h"

namespace mtac::stages {

// Writes what `plan` names under `out`; returns the part written (links and filmstrips), appends
// the files to `files` and any problem to `notes`. `evaluation` is the file `e` was read from.
report::ReplayPlan WriteReplayMedia(const std::filesystem::path& evaluation,
                                    const std::filesystem::path& out,
                                    const report::ReplayPlan& plan,
                                    std::vector<std::filesystem::path>& files,
                                    std::vector<std::string>& notes);

}  // namespace mtac::stages
