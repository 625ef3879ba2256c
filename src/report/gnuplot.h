#pragma once
// Figures through gnuplot (Debian's gnuplot-nox): a script with inline data blocks is written to
// a temporary file and run; the PNG is written to PATH.tmp and renamed.

#include <filesystem>
#include <string>

namespace mtac::report {

// Runs `script` (which must not set the terminal or output) and writes a PNG of width x height
// pixels to `png`. Throws mtac::Error naming the figure when gnuplot is missing or fails.
void RenderPng(const std::string& script, const std::filesystem::path& png, int width = 1000,
               int height = 600);

}  // namespace mtac::report
