#include "report/gnuplot.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mtac::report {

void RenderPng(const std::string& script, const std::filesystem::path& png, int width, int height) {
  if (png.has_parent_path()) std::filesystem::create_directories(png.parent_path());
  const std::filesystem::path temp_png = TemporaryPathFor(png);
  const std::filesystem::path script_path =
      std::filesystem::temp_directory_path() / ("mtac_plot_" + std::to_string(::getpid()) + ".gp");
  {
    std::ofstream out(script_path);
    out << "set terminal pngcairo noenhanced size " << width << "," << height << " font 'Sans,11'\n"
        << "set output '" << temp_png.string() << "'\n"
        << script << "\nset output\n";
    if (!out) throw Error(png.string() + ": cannot write the gnuplot script");
  }
  const std::string command = "gnuplot '" + script_path.string() + "' 2>/dev/null";
  const int status = std::system(command.c_str());
  std::filesystem::remove(script_path);
  if (status != 0 || !std::filesystem::exists(temp_png)) {
    std::filesystem::remove(temp_png);
    throw Error(png.string() + ": gnuplot failed (is gnuplot installed? run 'make deps')");
  }
  CommitTemporary(temp_png, png);
}

}  // namespace mtac::report
