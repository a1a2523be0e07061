#!/usr/bin/env bash
# Installs, builds and runs every test (GoogleTest and pytest, all registered with ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --preset default --no-tests=error "$@"
