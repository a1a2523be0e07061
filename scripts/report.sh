#!/usr/bin/env bash
# Installs, builds and runs the default report on the embedded corpus: out/report.md and out/report.json.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/fcv report --out out --ponce-m-max 8 --ponce-sample 2000 "$@"
