#!/usr/bin/env bash
# Installs mtac's JavaScript dependencies from the npm registry with `npm ci`, each at the version
# pinned in its package-lock.json:
#   web/                three.js, which the replay pages embed (mtac view, the report's replays)
#   tools/onnx_runtime/ onnxruntime-node (CPU), which runs exported policies in the tests and in
#                       docs/deployment.md's example consumer
# Idempotent: nothing is fetched when the pinned version is already there. Needs Node.js and npm
# (Debian's nodejs, npm; scripts/install_deps.sh). Install scripts are not run: three has none,
# and onnxruntime-node's would fetch GPU parts; its npm package carries the CPU library.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"

install() {  # install DIR PACKAGE
  local dir="$root/$1" package="$2" want have=""
  want=$(sed -n "/\"node_modules\/$package\"/,/}/s/.*\"version\": \"\([^\"]*\)\".*/\1/p" \
    "$dir/package-lock.json" | head -1)
  if [[ -f "$dir/node_modules/$package/package.json" ]]; then
    have=$(sed -n 's/.*"version": "\([^"]*\)".*/\1/p' "$dir/node_modules/$package/package.json" |
      head -1)
  fi
  if [[ -n "$want" && "$have" == "$want" ]]; then
    echo "web deps: $package $have present"
    return
  fi
  if ! command -v npm >/dev/null; then
    echo "web deps: npm not found; install Debian's nodejs and npm (scripts/install_deps.sh)" >&2
    exit 1
  fi
  echo "web deps: installing $package $want"
  (cd "$dir" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
}

install web three
install tools/onnx_runtime onnxruntime-node
