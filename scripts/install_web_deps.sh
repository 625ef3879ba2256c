#!/usr/bin/env bash
# Installs the JavaScript that mtac's replay pages embed (three.js, pinned in
# web/package-lock.json) into web/node_modules with `npm ci`. Idempotent: nothing is fetched when
# the pinned version is already there. Needs Node.js and npm (Debian's nodejs, npm) and the npm
# registry; install scripts are not run (three has none).
set -euo pipefail
cd "$(dirname "$0")/../web"
want=$(sed -n '/"node_modules\/three"/,/}/s/.*"version": "\([^"]*\)".*/\1/p' package-lock.json)
have=""
if [[ -f node_modules/three/package.json ]]; then
  have=$(sed -n 's/.*"version": "\([^"]*\)".*/\1/p' node_modules/three/package.json | head -1)
fi
if [[ -n "$want" && "$have" == "$want" ]]; then
  echo "web deps: three $have present"
  exit 0
fi
if ! command -v npm >/dev/null; then
  echo "web deps: npm not found; install Debian's nodejs and npm (scripts/install_deps.sh)" >&2
  exit 1
fi
echo "web deps: installing three $want"
npm ci --ignore-scripts --no-audit --no-fund --loglevel=error
