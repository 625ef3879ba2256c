#!/usr/bin/env bash
# Installs every Debian package mtac needs that is not yet present. Idempotent and quick when all
# are installed (one dpkg query, no network). Run as root on Debian bookworm (12) or newer.
#
# Simbody is not a Debian package here: scripts/build_simbody.sh builds the Release library that
# mtac links, and mtac finds it and the reference BLAS / LAPACK (libblas3, liblapack3) by RPATH,
# whatever the machine's libblas.so.3 alternative is (docs/building.md, "Math libraries").
# OpenBLAS (libopenblas0-openmp) is installed only so that the test suite can check that claim:
# installing it switches Debian's alternatives, which mtac must not notice.
# Chromium renders the replay pages headless (`mtac view`, the report's filmstrips, their test);
# three.js, which those pages embed, comes from the npm registry at the version pinned in
# web/package-lock.json (scripts/install_web_deps.sh, run by `make deps` after this script).
# ONNX (libonnx-dev, with protobuf's runtime) builds and checks the graphs of `mtac export`; the
# runtime that the tests run them with, onnxruntime-node, comes from the npm registry too
# (tools/onnx_runtime/package-lock.json). MuJoCo 2.2.2 (libmujoco-dev) is the second engine of
# the sim-to-sim check (`mtac evaluate --engine mujoco`, docs/simulation.md); its CMake target
# names /usr/include/libqhull_r, which only libqhull-dev installs. OpenMPI (libopenmpi-dev,
# openmpi-bin) runs `mpirun -np N mtac evaluate` (docs/cluster.md); without it mtac builds and
# runs as one process.
#
# `scripts/install_deps.sh --actuator-export` also installs PyTorch (python3-torch, Debian's
# 1.13.1), which only scripts/export_actuator_network.py needs: it reads legged_gym's TorchScript
# actuator network once into the committed data/actuator_nets/ (docs/simulation.md, "Actuator").
# Neither the build nor the tests need it.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev
  libblas3 liblapack3
  libopenblas0-openmp
  libhdf5-dev hdf5-tools
  libyaml-cpp-dev
  libcli11-dev
  catch2
  liburdfdom-dev
  libpng-dev
  nettle-dev
  gnuplot-nox
  chromium
  libonnx-dev libprotobuf-dev
  libmujoco-dev libqhull-dev
  libopenmpi-dev openmpi-bin
)
# Node.js and npm fetch three.js (scripts/install_web_deps.sh); a machine that has them from
# elsewhere (NodeSource) keeps its own.
command -v npm >/dev/null || packages+=(nodejs npm)
pins=()  # name=version for the packages installed at one exact version
if [[ "${1:-}" == "--actuator-export" ]]; then
  packages+=(python3-torch)
  pins+=(python3-torch=1.13.1+dfsg-4)
elif [[ $# -gt 0 ]]; then
  echo "install_deps.sh: unknown argument '$1' (expected none or --actuator-export)" >&2
  exit 2
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "deps: all ${#packages[@]} Debian packages present"
  exit 0
fi

if [[ $(id -u) -ne 0 ]]; then
  echo "deps: missing packages: ${missing[*]}; run 'make deps' as root (or install them with apt-get)" >&2
  exit 1
fi

echo "deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
for pin in "${pins[@]}"; do
  for i in "${!missing[@]}"; do [[ "${missing[$i]}" == "${pin%%=*}" ]] && missing[$i]=$pin; done
done
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "deps: done"
