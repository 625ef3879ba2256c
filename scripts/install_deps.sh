#!/usr/bin/env bash
# Installs every Debian package mtac needs that is not yet present. Idempotent and quick when all
# are installed (one dpkg query, no network). Run as root on Debian bookworm (12) or newer.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev
  libsimbody-dev
  libhdf5-dev hdf5-tools
  libyaml-cpp-dev
  libcli11-dev
  catch2
  liburdfdom-dev
  libpng-dev
  gnuplot-nox
)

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
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "deps: done"
