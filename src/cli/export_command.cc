#include "cli/export_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/output_lock.h"
#include "deploy/export_policy.h"

namespace mtac::cli {

namespace {
struct ExportOptions {
  std::filesystem::path policy;
  std::filesystem::path out;
};
}  // namespace

void AddExportCommand(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Write a policy as ONNX (the actor's mean) with its deployment contract as metadata and a "
      "YAML sidecar; the MTAC controller as its high-level graph plus one graph per expert");
  command
      ->add_option("--policy", o->policy,
                   "Policy file: an expert or generalist (train-expert) or the MTAC controller "
                   "(train-high)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", o->out, "The ONNX file to write (NAME.onnx; NAME.yaml beside it)")
      ->required();
  command->callback([o] {
    const OutputLock lock(o->out);
    for (const auto& f : deploy::ExportPolicy(o->policy, o->out))
      std::printf("export: %s -> %s\n", f.what.c_str(), f.path.c_str());
  });
}

}  // namespace mtac::cli
