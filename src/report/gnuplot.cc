#include "report/gnuplot.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mtac::report {
namespace {

bool EndsWithPngEnd(const std::filesystem::path& png) {
  // The IEND chunk: length 0, type "IEND", CRC AE 42 60 82.
  static constexpr unsigned char kEnd[12] = {0,   0,   0,    0,    'I',  'E',
                                             'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  std::ifstream in(png, std::ios::binary);
  in.seekg(0, std::ios::end);
  if (!in || in.tellg() < 12) return false;
  in.seekg(-12, std::ios::end);
  unsigned char tail[12] = {};
  in.read(reinterpret_cast<char*>(tail), 12);
  return in && std::equal(tail, tail + 12, kEnd);
}

}  // namespace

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
  // gnuplot exits 0 even when it could not write the whole picture (a full disk): a complete PNG
  // ends with its IEND chunk.
  if (!EndsWithPngEnd(temp_png)) {
    std::filesystem::remove(temp_png);
    throw Error(png.string() + ": gnuplot wrote an incomplete picture to " + temp_png.string() +
                " (is the disk full?); the previous file, if any, is unchanged");
  }
  CommitTemporary(temp_png, png);
}

}  // namespace mtac::report
