#!/usr/bin/env bash
# Regenerates corpus/regressions/: a seeded fcv fuzz campaign (planar, then spatial: --dim 3), then fcv shrink on the
# first reproducer of every float method that has faults (one file per method; classes in the campaign's order).
# Deterministic for a given seed.
set -euo pipefail
cd "$(dirname "$0")/.."
seed=${1:-2026}
tmp=$(mktemp -d)
./build/fcv fuzz --count 256 --seed "$seed" --reproducers "$tmp" --quiet > /dev/null
for m in $(./build/fcv methods | awk '$2 == "float" && $4 ~ /^planar/ {print $1}'); do
  f=$(ls "$tmp"/"$m"--*.contacts 2>/dev/null | head -1 || true)
  [ -n "$f" ] || { echo "make_regressions: $m has no fault in this campaign" >&2; continue; }
  ./build/fcv shrink "$f" --method "$m" --out corpus/regressions
done
./build/fcv fuzz --dim 3 --count 16 --seed "$seed" --reproducers "$tmp/3d" --quiet > /dev/null
for m in $(./build/fcv methods | awk '$2 == "float" && $4 ~ /^spatial/ {print $1}'); do
  # the first class whose reproducer still disagrees on its own (socp-float's verdict on a grasp can differ when the
  # grasp is solved alone rather than within the campaign's batch; such a reproducer is skipped)
  for c in nudged-exact concurrent parallel-faces mirrored-repeated opposite-normals exponents rational-rotation; do
    f="$tmp/3d/$m--$c.contacts"
    [ -f "$f" ] || continue
    if ./build/fcv shrink "$f" --method "$m" --out corpus/regressions 2>/dev/null; then break; fi
  done
done
rm -rf "$tmp"
