#!/usr/bin/env bash
# Installs, builds and runs every test: GoogleTest and pytest (all registered with ctest), then the libFuzzer
# targets, built with clang and the address/undefined sanitizers, each for a bounded smoke run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --preset default --no-tests=error "$@"
bash fuzz/build.sh
bash fuzz/smoke.sh 12
