#pragma once
// The JavaScript that replay pages embed, built into the binary (CMakeLists.txt here): three.js's
// minified ES module and its licence, from web/node_modules at the version web/package-lock.json
// pins (scripts/install_web_deps.sh), and the page's own script web/replay.js.

#include <string_view>

namespace mtac::view {

// Whether three.js was found when mtac was configured; without it no page can be written.
bool HaveThreeJs();
std::string_view ThreeJsModule();
std::string_view ThreeJsLicense();
std::string_view ReplayScript();

}  // namespace mtac::view
