#pragma once
// `mtac export` (docs/deployment.md): a trained policy file as ONNX graphs with their deployment
// contract.
//  - A low-level policy (schema mtac.policy): OUT.onnx, the actor's mean (input `obs`
//    [batch, observation_size], output `actions` [batch, action_size]), its contract as
//    metadata_props, and OUT.yaml, the same keys as YAML.
//  - The MTAC controller (schema mtac.high_policy): OUT.onnx, the high-level actor's mean (input
//    `obs_high`, output `action_high`: one confidence per expert, then the raw duration), with the
//    controller's manifest as metadata_props and OUT.yaml; and each expert as OUT.EXPERT.onnx with
//    its own contract (OUT.EXPERT.yaml), as above. The manifest names the expert files.
// Every file is written atomically; nothing is written when any graph fails ONNX's checker.

#include <filesystem>
#include <string>
#include <vector>

namespace mtac::deploy {

struct ExportedFile {
  std::filesystem::path path;
  std::string what;  // "expert stairs: actor mean", "contract", ...
};

std::vector<ExportedFile> ExportPolicy(const std::filesystem::path& policy_path,
                                       const std::filesystem::path& onnx_path);

// OUT.yaml for OUT.onnx.
std::filesystem::path SidecarPath(const std::filesystem::path& onnx_path);

}  // namespace mtac::deploy
