#include "view/web_assets.h"

// Each file is assembled into read-only data with .incbin (the paths come from CMake), so the
// build reads it directly and a change of the file rebuilds this object (OBJECT_DEPENDS).
#define MTAC_EMBED(symbol, path)                                                         \
  asm(".section .rodata\n.global " #symbol "\n.balign 16\n" #symbol ":\n.incbin \"" path \
      "\"\n.global " #symbol "_end\n" #symbol "_end:\n.byte 0\n.previous\n");            \
  extern "C" const char symbol[];                                                        \
  extern "C" const char symbol##_end[];

MTAC_EMBED(mtac_replay_js, MTAC_REPLAY_JS_PATH)
#if MTAC_HAVE_THREE_JS
MTAC_EMBED(mtac_three_js, MTAC_THREE_JS_PATH)
MTAC_EMBED(mtac_three_license, MTAC_THREE_LICENSE_PATH)
#endif

namespace mtac::view {

std::string_view ReplayScript() {
  return {mtac_replay_js, static_cast<size_t>(mtac_replay_js_end - mtac_replay_js)};
}

#if MTAC_HAVE_THREE_JS
bool HaveThreeJs() { return true; }
std::string_view ThreeJsModule() {
  return {mtac_three_js, static_cast<size_t>(mtac_three_js_end - mtac_three_js)};
}
std::string_view ThreeJsLicense() {
  return {mtac_three_license, static_cast<size_t>(mtac_three_license_end - mtac_three_license)};
}
#else
bool HaveThreeJs() { return false; }
std::string_view ThreeJsModule() { return {}; }
std::string_view ThreeJsLicense() { return {}; }
#endif

}  // namespace mtac::view
