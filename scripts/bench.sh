#!/usr/bin/env bash
# Builds fcv, writes the n = 400 corpus for the growth runs (build/bench-corpus-400), and runs the benchmarks.
# Benchmarks print ratios measured in the same run; nothing is asserted on time.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
.venv/bin/python scripts/gen_corpus_2d.py build/bench-corpus-400 --count 400
./build/fcv_bench_exact
./build/fcv_bench_findints --dir400 build/bench-corpus-400 "$@"
./build/fcv_bench_complete
./build/fcv_bench_nsc
./build/fcv_bench_ponce
