#!/usr/bin/env bash
# Builds fcv's libFuzzer targets the way OSS-Fuzz and ClusterFuzzLite expect: $CXX, $CXXFLAGS,
# $LIB_FUZZING_ENGINE and $OUT are honoured when set; locally they default to clang, address + undefined
# sanitizers, libFuzzer, and OUT=build-fuzz/out. Writes $OUT/<target> and $OUT/<target>_seed_corpus.zip.
# The same sources build for AFL++ (CC=afl-clang-fast CXX=afl-clang-fast++ LIB_FUZZING_ENGINE=<its driver>).
set -euo pipefail
cd "$(dirname "$0")/.."

: "${CXX:=clang++}"
: "${CXXFLAGS:=-O1 -fno-omit-frame-pointer -gline-tables-only -fsanitize=address,undefined -fno-sanitize-recover=undefined -fsanitize=fuzzer-no-link}"
: "${LIB_FUZZING_ENGINE:=-fsanitize=fuzzer}"
: "${OUT:=$PWD/build-fuzz/out}"
# fcv's addition to any CXXFLAGS: library templates get no coverage instrumentation (fuzz/coverage_ignorelist.txt)
CXXFLAGS="$CXXFLAGS -fsanitize-coverage-ignorelist=$PWD/fuzz/coverage_ignorelist.txt"
# The build type only adds NDEBUG (as the release build has): optimisation and debug information come from CXXFLAGS.
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-DNDEBUG \
  -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_CXX_FLAGS="$CXXFLAGS" -DCMAKE_EXE_LINKER_FLAGS="$CXXFLAGS" \
  -DBUILD_TESTING=OFF -DFCV_FUZZ_TARGETS=ON -DFCV_FUZZ_ENGINE="$LIB_FUZZING_ENGINE" >/dev/null
cmake --build build-fuzz --target fuzz_contacts_parser fuzz_planar_differential fuzz_planar_batch fuzz_spatial_differential
mkdir -p "$OUT"
cp build-fuzz/fuzz_contacts_parser build-fuzz/fuzz_planar_differential build-fuzz/fuzz_planar_batch build-fuzz/fuzz_spatial_differential "$OUT"/
python3 fuzz/make_seeds.py "$OUT"
echo "fuzz/build.sh: targets and seed corpora in $OUT" >&2
