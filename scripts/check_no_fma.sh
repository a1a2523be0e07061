#!/usr/bin/env bash
# scripts/check_no_fma.sh OBJECT... — fails if any object file but naive_fma's contains a fused multiply-add
# instruction: -ffp-contract=off must keep every float method (and the vector kernels compiled with -mavx2 and
# -mavx512f, which have FMA available) at two roundings per product and sum. Run by ctest.
set -euo pipefail
bad=0
for o in "$@"; do
  case "$o" in *naive_fma*) continue ;; esac
  n=$(objdump -d --no-show-raw-insn "$o" | grep -cE '\svfn?m(add|sub)' || true)
  if [ "$n" != 0 ]; then echo "fcv: $o: $n FMA instructions" >&2; bad=1; fi
done
[ "$bad" = 0 ] && echo "no FMA instructions in $# object files (naive_fma excepted)"
exit $bad
