# mtac::deploy: policies that leave mtac (mtac export, docs/deployment.md): ONNX graphs of the
# actors, built with Debian's ONNX library and its protobuf types and checked by its checker,
# with their deployment contract (metadata_props and a YAML sidecar).
add_library(mtac_deploy STATIC
  deployment_contract.cc
  export_policy.cc
  onnx_mlp.cc)
target_link_libraries(mtac_deploy PUBLIC mtac_core mtac_sim mtac_rl mtac_policy mtac_hrl onnx onnx_proto
                      yaml-cpp)
mtac_warnings(mtac_deploy)
