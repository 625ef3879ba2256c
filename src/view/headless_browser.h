#pragma once
// Screenshots of pages with Debian's headless Chromium (installed by scripts/install_deps.sh):
// the report's filmstrips. WebGL runs on SwiftShader, Chromium's software renderer, so no GPU or
// display is needed.

#include <filesystem>
#include <string>

namespace mtac::view {

// Whether a `chromium` is on PATH.
bool HaveChromium();

// Renders `page`#`fragment` in a width x height window and writes the screenshot to `png`
// (atomically: a complete PNG or nothing). One-line mtac::Error when Chromium fails.
void Screenshot(const std::filesystem::path& page, const std::string& fragment, int width,
                int height, const std::filesystem::path& png);

}  // namespace mtac::view
