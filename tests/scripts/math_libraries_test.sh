#!/usr/bin/env bash
# mtac's numbers do not depend on the machine's BLAS / LAPACK (docs/building.md, "Math libraries").
# With OpenBLAS first on LD_LIBRARY_PATH (as Debian's alternatives make it once libopenblas0 is
# installed), mtac must still load the reference libraries, replay a bit-exact trajectory, and
# write the same rollout as with the reference libraries first. Exit 77 (skipped) only where no
# OpenBLAS is installed (`make deps` installs libopenblas0-openmp, so CI always runs it).
#   math_libraries_test.sh MTAC_BINARY SIM_TESTS_BINARY SOURCE_DIR
set -euo pipefail
mtac=$1 sim_tests=$2 src=$3
arch=$(gcc -print-multiarch 2>/dev/null || echo x86_64-linux-gnu)
openblas=
for d in /usr/lib/"$arch"/openblas-openmp /usr/lib/"$arch"/openblas-pthread /usr/lib/"$arch"/openblas-serial; do
  [[ -f $d/liblapack.so.3 ]] && { openblas=$d; break; }
done
if [[ -z $openblas ]]; then
  echo "SKIPPED: no OpenBLAS under /usr/lib/$arch (make deps installs libopenblas0-openmp)"
  exit 77
fi
reference=/usr/lib/$arch/lapack:/usr/lib/$arch/blas
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

# 1. The switch is real: without mtac's DT_RPATH, Simbody's own library would load OpenBLAS.
simtk=$(ldd "$mtac" | awk '/libSimTKcommon/ {print $3}')
[[ -n $simtk ]] || fail "ldd $mtac shows no libSimTKcommon"
# (Outputs go through variables: `cmd | grep -q` fails under pipefail when grep exits first.)
switched=$(LD_LIBRARY_PATH=$openblas ldd "$simtk")
grep -q "liblapack.so.3 => $openblas/" <<<"$switched" ||
  fail "LD_LIBRARY_PATH=$openblas does not switch $simtk's LAPACK; the test proves nothing here"

# 2. mtac loads the reference libraries and the Release Simbody whatever LD_LIBRARY_PATH says.
for path in "$openblas" "$reference"; do
  LD_LIBRARY_PATH=$path "$mtac" math-env >"$work/env.txt"
  grep -q "^lapack /usr/lib/$arch/lapack/" "$work/env.txt" || fail "LD_LIBRARY_PATH=$path: $(cat "$work/env.txt")"
  grep -q "^blas /usr/lib/$arch/blas/" "$work/env.txt" || fail "LD_LIBRARY_PATH=$path: $(cat "$work/env.txt")"
  ! grep -q "^openblas" "$work/env.txt" || fail "LD_LIBRARY_PATH=$path loaded OpenBLAS: $(cat "$work/env.txt")"
done
simtk_libs=$(ldd "$mtac" | grep libSimTK)
if grep -qv " => /opt/mtac/" <<<"$simtk_libs"; then
  fail "libSimTK* not all from the Release build: $simtk_libs"
fi

# 3. A trajectory whose hash OpenBLAS changes (bilinear_golden_test.cc) keeps the reference hash.
LD_LIBRARY_PATH=$openblas "$sim_tests" "[golden]" >"$work/golden.txt" 2>&1 ||
  { cat "$work/golden.txt"; fail "the golden trajectory changed with OpenBLAS on LD_LIBRARY_PATH"; }

# 4. A short evaluation (two 6 s episodes of the committed flat policy) gives identical rollouts.
for name in openblas reference; do
  path=$openblas; [[ $name == reference ]] && path=$reference
  (cd "$src" && LD_LIBRARY_PATH=$path "$mtac" play --policy artifacts/policies/flat.h5 \
    --terrain plane --command 1.0 0.0 0.3 --duration 6 --episodes 2 --seed 3 --threads 1 \
    --out "$work/$name.h5" >"$work/$name.log" 2>&1) || { cat "$work/$name.log"; fail "play ($name)"; }
done
# Every dataset, compared by an independent reader (h5diff per dataset: the root attributes hold
# the creation time, which may differ by a second).
datasets=0
while read -r path kind _; do
  [[ $kind == Dataset ]] || continue
  h5diff "$work/openblas.h5" "$work/reference.h5" "$path" "$path" >"$work/diff.txt" 2>&1 ||
    { head -20 "$work/diff.txt"; fail "rollout dataset $path differs between OpenBLAS and the reference libraries"; }
  datasets=$((datasets + 1))
done < <(h5ls -r "$work/reference.h5")
[[ $datasets -gt 0 ]] || fail "the rollout file has no datasets"
echo "math libraries: pinned (reference BLAS / LAPACK, Release Simbody); golden trajectory and $datasets rollout datasets identical with $openblas first on LD_LIBRARY_PATH"
