#include "sim/math_environment.h"

#include <link.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/sha256.h"

namespace mtac::sim {
namespace {

// The role of a shared object by its file name, or "" when it is not a math library.
std::string RoleOf(const std::string& name) {
  auto starts = [&](const char* prefix) { return name.rfind(prefix, 0) == 0; };
  if (starts("libopenblas")) return "openblas";
  if (starts("libblas.so") || starts("libcblas.so") || starts("libblis") || starts("libmkl"))
    return "blas";
  if (starts("liblapack.so")) return "lapack";
  if (starts("libSimTK")) return "simbody";
  return "";
}

int Collect(dl_phdr_info* info, size_t, void* out) {
  if (info->dlpi_name == nullptr || info->dlpi_name[0] == '\0') return 0;
  std::error_code ec;
  const std::filesystem::path path = std::filesystem::canonical(info->dlpi_name, ec);
  if (ec) return 0;
  const std::string role = RoleOf(path.filename().string());
  if (!role.empty())
    static_cast<std::vector<MathLibrary>*>(out)->push_back({role, path.string(), ""});
  return 0;
}

// "recipe N" and "from SOURCE.dsc" of the Release build's stamp next to its lib/ directory.
std::string SimbodyBuild(const std::vector<MathLibrary>& libraries) {
  for (const MathLibrary& lib : libraries) {
    if (lib.role != "simbody") continue;
    const auto stamp =
        std::filesystem::path(lib.path).parent_path().parent_path() / ".mtac-simbody-release.stamp";
    std::ifstream in(stamp);
    if (!in) return "not mtac's Release build (no stamp next to its lib/)";
    std::string recipe, built;
    std::getline(in, recipe);
    std::getline(in, built);
    const size_t from = built.find(" from ");
    return "release " + recipe + (from == std::string::npos ? "" : built.substr(from));
  }
  return "unknown";
}

MathEnvironment Detect() {
  MathEnvironment env;
  dl_iterate_phdr(Collect, &env.libraries);
  std::sort(env.libraries.begin(), env.libraries.end(), [](const auto& a, const auto& b) {
    return a.role != b.role ? a.role < b.role : a.path < b.path;
  });
  env.libraries.erase(std::unique(env.libraries.begin(), env.libraries.end(),
                                  [](const auto& a, const auto& b) { return a.path == b.path; }),
                      env.libraries.end());
  for (MathLibrary& lib : env.libraries) {
    lib.sha256 = Sha256File(lib.path);
    const std::filesystem::path p(lib.path);
    // Simbody's directory is where it was installed, not what it computes: only its file names.
    env.fingerprint_text += lib.role + " " + p.filename().string() +
                            (lib.role == "simbody" ? "" : " in " + p.parent_path().string()) + "\n";
  }
  env.simbody_build = SimbodyBuild(env.libraries);
  env.fingerprint_text += "simbody build " + env.simbody_build + "\n";
  return env;
}

}  // namespace

const MathEnvironment& CurrentMathEnvironment() {
  static const MathEnvironment env = Detect();
  return env;
}

void StampMathEnvironment(ArtifactHeader& header) {
  const MathEnvironment& env = CurrentMathEnvironment();
  header.math_environment = env.fingerprint_text;
  header.math_libraries.clear();
  for (const MathLibrary& lib : env.libraries)
    header.math_libraries.push_back(lib.role + " " + lib.path + " " + lib.sha256);
}

}  // namespace mtac::sim
