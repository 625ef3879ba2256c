#pragma once
// The replay page of one trial: a single HTML file with everything embedded (three.js, the page
// script web/replay.js, the trial's data as base64 arrays), so that it opens in any browser with no
// network. Controls: play / pause, scrub, speed 0.25-4x, a camera that follows the base (drag to
// orbit, wheel to zoom) or shows the whole course from the side; feet in contact turn green; the
// active expert, the command and the measured velocity are shown as text, the outcome at the end.

#include <string>

#include "view/replay.h"

namespace mtac::view {

// Throws mtac::Error when the binary was built without three.js (view/web_assets.h).
std::string ReplayPage(const Replay& replay);

}  // namespace mtac::view
