#!/usr/bin/env bash
# Installs, builds and runs the default report on the embedded corpus: report/report.md and report/report.json.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/fcv report --out report "$@"
