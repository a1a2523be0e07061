#!/usr/bin/env bash
# Builds fcv's libFuzzer targets the way OSS-Fuzz and ClusterFuzzLite expect: $CXX, $CXXFLAGS,
# $LIB_FUZZING_ENGINE and $OUT are honoured when set; locally they default to clang, address + undefined
# sanitizers, libFuzzer, and OUT=build-fuzz/out. Writes $OUT/<target> and $OUT/<target>_seed_corpus.zip.
# The same sources build for AFL++ (CC=afl-clang-fast CXX=afl-clang-fast++ LIB_FUZZING_ENGINE=<its driver>).
# `fuzz/build.sh --no-sanitizers` builds the same targets without sanitizers, at -O2, in build-fuzz-nosan (OUT
# build-fuzz-nosan/out): the build of long campaigns (docs/fuzzing.md §Campaigns), several times faster.
set -euo pipefail
cd "$(dirname "$0")/.."

: "${CXX:=clang++}"
bdir=build-fuzz
sanitizers="-O1 -fno-omit-frame-pointer -gline-tables-only -fsanitize=address,undefined -fno-sanitize-recover=undefined"
if [ "${1:-}" = --no-sanitizers ]; then
  bdir=build-fuzz-nosan
  sanitizers="-O2 -fno-omit-frame-pointer -gline-tables-only"
fi
: "${CXXFLAGS:=$sanitizers -fsanitize=fuzzer-no-link}"
: "${LIB_FUZZING_ENGINE:=-fsanitize=fuzzer}"
: "${OUT:=$PWD/$bdir/out}"
# fcv's addition to any CXXFLAGS: library templates get no coverage instrumentation (fuzz/coverage_ignorelist.txt)
CXXFLAGS="$CXXFLAGS -fsanitize-coverage-ignorelist=$PWD/fuzz/coverage_ignorelist.txt"
# The build type only adds NDEBUG (as the release build has): optimisation and debug information come from CXXFLAGS.
cmake -S . -B "$bdir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-DNDEBUG \
  -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_CXX_FLAGS="$CXXFLAGS" -DCMAKE_EXE_LINKER_FLAGS="$CXXFLAGS" \
  -DBUILD_TESTING=OFF -DFCV_PYTHON_MODULE=OFF -DFCV_FUZZ_TARGETS=ON -DFCV_FUZZ_ENGINE="$LIB_FUZZING_ENGINE" >/dev/null
cmake --build "$bdir" --target fuzz_contacts_parser fuzz_planar_differential fuzz_planar_batch fuzz_spatial_differential
mkdir -p "$OUT"
for t in fuzz_contacts_parser fuzz_planar_differential fuzz_planar_batch fuzz_spatial_differential; do cp "$bdir/$t" "$OUT"/; done
python3 fuzz/make_seeds.py "$OUT"
echo "fuzz/build.sh: targets and seed corpora in $OUT" >&2
