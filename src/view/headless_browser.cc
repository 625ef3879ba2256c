#include "view/headless_browser.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.h"

namespace mtac::view {
namespace {

std::string Quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A PNG that ends with its IEND chunk (a truncated file does not).
bool CompletePng(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const std::string kIend("IEND\xAE\x42\x60\x82", 8);
  return bytes.size() > 16 && bytes.compare(0, 4, "\x89PNG") == 0 &&
         bytes.compare(bytes.size() - 8, 8, kIend) == 0;
}

}  // namespace

bool HaveChromium() { return std::system("command -v chromium > /dev/null 2>&1") == 0; }

void Screenshot(const std::filesystem::path& page, const std::string& fragment, int width,
                int height, const std::filesystem::path& png) {
  const std::filesystem::path tmp = png.string() + ".tmp.png";
  const std::filesystem::path log = png.string() + ".chromium.log";
  const std::string url = "file://" + std::filesystem::absolute(page).string() + "#" + fragment;
  const std::string command =
      "timeout 120 chromium --headless --no-sandbox --disable-dev-shm-usage "
      "--enable-unsafe-swiftshader --use-angle=swiftshader --hide-scrollbars "
      "--virtual-time-budget=5000 --window-size=" +
      std::to_string(width) + "," + std::to_string(height) +
      " --screenshot=" + Quoted(tmp.string()) + " " + Quoted(url) + " > " + Quoted(log.string()) +
      " 2>&1";
  const int status = std::system(command.c_str());
  if (status != 0 || !CompletePng(tmp)) {
    std::filesystem::remove(tmp);
    throw Error(png.string() + ": headless Chromium failed (status " + std::to_string(status) +
                "; its output is in " + log.string() + ")");
  }
  std::filesystem::remove(log);
  std::filesystem::rename(tmp, png);
}

}  // namespace mtac::view
