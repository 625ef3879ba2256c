#!/usr/bin/env bash
# Builds Simbody 3.7 in Release (-O2 -DNDEBUG) from Debian's own source package and installs it
# outside the source tree. Debian's libsimbody3.7 is a checked build (no NDEBUG), 1.4-1.9x slower.
# Idempotent: when the stamp file names this recipe's version the build is found again and nothing
# is done; a build made by an older recipe is rebuilt.
#
# The libraries carry no RUNPATH of their own: mtac's executables name the Release prefix and the
# reference BLAS / LAPACK directories in their DT_RPATH, which the dynamic linker then applies to
# every library they load, before LD_LIBRARY_PATH and the machine's alternatives (docs/building.md,
# "Math libraries"). A RUNPATH here would switch that off for Simbody's own dependencies.
#
#   MTAC_SIMBODY_PREFIX  install prefix (default /opt/mtac/simbody-3.7-release)
#   MTAC_SIMBODY_JOBS    parallel compile jobs (default: nproc)
#
# About 8 minutes on 2 cores (measured 449 s). Needs root only to add the deb-src entry and to
# install the few build dependencies (cmake, g++, BLAS/LAPACK headers, dpkg-dev) when missing.
set -euo pipefail

prefix="${MTAC_SIMBODY_PREFIX:-/opt/mtac/simbody-3.7-release}"
jobs="${MTAC_SIMBODY_JOBS:-$(nproc)}"
stamp="$prefix/.mtac-simbody-release.stamp"
recipe="recipe 2"  # bump when the build below changes

if [[ -f "$stamp" && "$(head -n1 "$stamp")" == "$recipe" ]]; then
  echo "simbody: Release build found at $prefix"
  exit 0
fi
if [[ -f "$stamp" ]]; then
  echo "simbody: the build at $prefix is from an older recipe; rebuilding"
  rm -rf "$prefix"
fi

echo "simbody: no Release build at $prefix; building from Debian's source package"

need=(build-essential cmake dpkg-dev liblapack-dev libblas-dev)
missing=()
for p in "${need[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

src_list=/etc/apt/sources.list.d/mtac-debian-src.sources
have_src=0
if apt-cache showsrc simbody 2>/dev/null | grep -q '^Package: simbody'; then have_src=1; fi

if [[ ${#missing[@]} -gt 0 || $have_src -eq 0 ]] && [[ $(id -u) -ne 0 ]]; then
  echo "simbody: need root to install ${missing[*]:-nothing} and a deb-src entry; run 'make deps' as root" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
if [[ $have_src -eq 0 ]]; then
  echo "simbody: adding deb-src entry $src_list"
  cat >"$src_list" <<'EOF'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
  apt-get update -qq
fi
if [[ ${#missing[@]} -gt 0 ]]; then
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

work=$(mktemp -d /tmp/mtac-simbody-build.XXXXXX)
trap 'rm -rf "$work"' EXIT
chmod 755 "$work"
cd "$work"
apt-get source -qq --download-only simbody >/dev/null
dpkg-source --no-check -x simbody_*.dsc src >/dev/null
[[ -f src/CMakeLists.txt ]] || { echo "simbody: unpacked source has no CMakeLists.txt in $work/src" >&2; exit 1; }

cmake -S src -B build -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" -DCMAKE_C_FLAGS_RELEASE="-O2 -DNDEBUG" \
  -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib \
  -DBUILD_TESTING=OFF -DBUILD_EXAMPLES=OFF -DBUILD_VISUALIZER=OFF -DSIMBODY_VISUALIZER_INSTALL_DIR="$prefix/libexec/simbody" \
  -DBUILD_STATIC_LIBRARIES=OFF -DINSTALL_DOCS=OFF -DCMAKE_SKIP_INSTALL_RPATH=ON >build.log 2>&1 ||
  { tail -30 build.log >&2; echo "simbody: configure failed" >&2; exit 1; }
cmake --build build -j "$jobs" >>build.log 2>&1 ||
  { tail -30 build.log >&2; echo "simbody: build failed" >&2; exit 1; }
cmake --install build >>build.log 2>&1 ||
  { tail -30 build.log >&2; echo "simbody: install failed" >&2; exit 1; }

[[ -n $(find "$prefix" -name 'SimbodyConfig.cmake' -print -quit) ]] ||
  { echo "simbody: installed tree at $prefix has no SimbodyConfig.cmake" >&2; exit 1; }
{
  echo "$recipe"
  date -u +"built %Y-%m-%dT%H:%M:%SZ from $(ls "$work"/simbody_*.dsc | xargs -n1 basename)"
} >"$stamp"
echo "simbody: Release build installed at $prefix"
