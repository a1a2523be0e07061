#!/usr/bin/env bash
# Writes every fcv output the harness produces (report, compare JSON 2D and 3D, fuzz JSON, enumerate, classify,
# methods) with timing left out, into OUTDIR, so two builds can be compared byte for byte (diff -r).
#   scripts/snapshot_outputs.sh FCV OUTDIR [EXTRA ARGS FOR EVERY COMMAND, e.g. --threads 1]
# Timing fields ("seconds", "oracle_seconds", ...) are removed from compare JSON by scripts/strip_timing.py when
# the binary has no --no-timing for compare.
set -euo pipefail
FCV=$(realpath "$1"); OUT=$2; shift 2
EXTRA=("$@")
cd "$(dirname "$0")/.."
mkdir -p "$OUT"
PY=.venv/bin/python
notime=()
if "$FCV" compare --help 2>&1 | grep -q -- --no-timing; then notime=(--no-timing); fi
cmp2() { local name=$1; shift; [ -s "$OUT/$name.json" ] && return 0;  # resume: keep what is there
         "$FCV" compare "$@" "${notime[@]}" "${EXTRA[@]}" --quiet --json "$OUT/$name.json" > "$OUT/$name.txt" 2>/dev/null || echo "exit $?" >> "$OUT/$name.txt";
         $PY scripts/strip_timing.py "$OUT/$name.json"; }
F2=naive,naive-fma,naive-corrected,naive-ld,findints,findints-corrected,findints-exact,qd,qhull-graspit,qhull-openrave,qhull-simox,exact-gmp,quickhull
cmp2 c2-hexagon corpus/2d/hexagon.contacts --methods $F2,scipy-hull --sample 3000 --seed 7
$PY - "$OUT/hex40.contacts" <<'PYEOF'
import sys
lines = open('corpus/2d/hexagon.contacts').read().splitlines()
head = [l for l in lines if not l.startswith('#')][:5]
rows = [l for l in lines if not l.startswith('#')][5:]
head[4] = 'count 40'
open(sys.argv[1], 'w').write('\n'.join(head + rows[::5][:40]) + '\n')
PYEOF
cmp2 c2-circle-all corpus/2d/circle.contacts --methods naive,findints,findints-corrected,qd,naive-corrected --check-oracles
cmp2 c2-hex40-peers "$OUT/hex40.contacts" --methods qhull-graspit,qhull-openrave,qhull-simox,naive,findints
cmp2 c2-rect-geo corpus/2d/rectangle-tilted.contacts --methods naive,findints --geometry corpus/2d-exact/rectangle-tilted.contacts
cmp2 c2-rect-geo-peer corpus/2d/rectangle-tilted.contacts --methods qhull-graspit,naive --geometry corpus/2d-exact/rectangle-tilted.contacts --sample 100000 --seed 9
cmp2 c2-circle-geo corpus/2d-exact/unit/circle.contacts --methods naive,findints --geometry corpus/2d-exact/circle.contacts --sample 20000 --seed 3
cmp2 c2-lp corpus/2d/star.contacts --methods naive,qhull-simox --oracle lp --sample 2000 --seed 1
"$FCV" compare corpus/2d/ellipse.contacts --methods naive,qd --sample 500 --certificates "$OUT/cert2.json" "${notime[@]}" "${EXTRA[@]}" --quiet > /dev/null 2>&1 || true
F3=linearized-4,linearized-8,qhull6-8,nsc-filter,nsc-filter-mpfr,nsc-filter-exact,nsc-filter-corrected,nsc-filter-corrected-exact
cmp2 c3-cube corpus/3d/cube.contacts --methods $F3,socp-float --sample 1500 --seed 5
cmp2 c3-sphere corpus/3d/sphere.contacts --methods $F3 --sample 1500 --seed 2 --check-oracles
cmp2 c3-geo corpus/3d-exact/unit/cylinder.contacts --methods linearized-4,nsc-filter --geometry corpus/3d-exact/cylinder.contacts --sample 800
"$FCV" compare corpus/3d/tetrahedron.contacts --methods linearized-4 --sample 3000 --certificates "$OUT/cert3.json" "${notime[@]}" "${EXTRA[@]}" --quiet > /dev/null 2>&1 || true
for f in fuzz2:2:300 fuzz3:3:24; do n=${f%%:*}; d=${f#*:}; d=${d%%:*}; k=${f##*:};
  [ -s "$OUT/$n.json" ] && continue
  "$FCV" fuzz --dim $d --count $k --seed 11 --json "$OUT/$n.json" "${EXTRA[@]}" --quiet > "$OUT/$n.txt" 2>/dev/null || echo "exit $?" >> "$OUT/$n.txt"
  $PY scripts/strip_timing.py "$OUT/$n.json"; done
[ -s "$OUT/fuzz2w.json" ] || "$FCV" fuzz --dim 2 --count 300 --seed 4 --whole-sets 3 --json "$OUT/fuzz2w.json" "${EXTRA[@]}" --quiet > "$OUT/fuzz2w.txt" 2>/dev/null || true
$PY scripts/strip_timing.py "$OUT/fuzz2w.json"
for m in naive findints findints-exact exact qhull-graspit; do
  [ -s "$OUT/enum-rect-$m.sha" ] && continue
  "$FCV" enumerate "$OUT/hex40.contacts" --method $m --out "$OUT/enum-hex40-$m.txt" "${EXTRA[@]}" --quiet 2>/dev/null || true
  [ $m = qhull-graspit ] && continue
  "$FCV" enumerate corpus/2d/rectangle.contacts --method $m --out "$OUT/enum-rect-$m.txt" "${EXTRA[@]}" --quiet 2>/dev/null || true
  sha256sum < "$OUT/enum-rect-$m.txt" > "$OUT/enum-rect-$m.sha"; rm -f "$OUT/enum-rect-$m.txt"
done
$PY - "$OUT/tet12.contacts" <<'PYEOF'
import sys
rows = [l for l in open('corpus/3d/tetrahedron.contacts').read().splitlines() if not l.startswith('#')]
head, body = rows[:5], rows[5:]
head[4] = 'count 12'
open(sys.argv[1], 'w').write('\n'.join(head + body[::8][:12]) + '\n')
PYEOF
[ -s "$OUT/enum3-tet12.txt" ] || "$FCV" enumerate "$OUT/tet12.contacts" --method complete --out "$OUT/enum3-tet12.txt" "${EXTRA[@]}" --quiet 2>/dev/null || true
[ -s "$OUT/classify.txt" ] || "$FCV" classify corpus/2d/hexagon.contacts --method naive --quads "$OUT/enum-hex40-naive.txt" > "$OUT/classify.txt" 2>/dev/null || true
"$FCV" methods > "$OUT/methods.txt"
echo "snapshot (compare/fuzz/enumerate) written to $OUT" >&2
if [ "${SNAPSHOT_REPORT:-1}" = 1 ]; then
  "$FCV" report --out "$OUT/report" --no-timing "${EXTRA[@]}" --quiet 2>/dev/null
fi
