#pragma once
// Runs exported graphs in a real ONNX runtime for the deploy tests: onnxruntime-node (CPU) under
// Debian's nodejs, from tools/onnx_runtime (pinned in its package-lock.json; installed by
// scripts/install_web_deps.sh).

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "test_util.h"

namespace mtac::testing {

inline std::filesystem::path OnnxRuntimeDir() {
  return std::filesystem::path(MTAC_SOURCE_DIR) / "tools" / "onnx_runtime";
}

// Fails (does not skip) when the runtime is not installed: `make test` installs it.
inline void RequireOnnxRuntime() {
  INFO("onnxruntime-node missing: run scripts/install_web_deps.sh (make deps)");
  REQUIRE(std::filesystem::exists(OnnxRuntimeDir() / "node_modules" / "onnxruntime-node"));
}

// `node SCRIPT ARGS` in tools/onnx_runtime; its stdout. REQUIREs exit status 0.
inline std::string RunNode(const std::string& script, const std::string& args,
                           const std::filesystem::path& scratch) {
  const std::filesystem::path out = scratch / "node_stdout", err = scratch / "node_stderr";
  const std::string command = "cd '" + OnnxRuntimeDir().string() + "' && node " + script + " " +
                              args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  INFO("node " << script << " " << args << "\n" << ReadText(err));
  REQUIRE(status == 0);
  return ReadText(out);
}

inline void WriteFloats(const std::filesystem::path& path, const std::vector<float>& values) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(values.data()),
            static_cast<std::streamsize>(values.size() * sizeof(float)));
}

inline std::vector<float> ReadFloats(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  std::vector<float> values(static_cast<size_t>(in.tellg()) / sizeof(float));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(values.data()),
          static_cast<std::streamsize>(values.size() * sizeof(float)));
  return values;
}

// Every number in `text`, in order (for the consumer's JSON output).
inline std::vector<double> NumbersIn(const std::string& text) {
  static const std::regex number(R"(-?\d+(\.\d+)?([eE][-+]?\d+)?)");
  std::vector<double> values;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
       it != std::sregex_iterator(); ++it)
    values.push_back(std::stod(it->str()));
  return values;
}

}  // namespace mtac::testing
