#!/usr/bin/env bash
# Installs the dependencies (idempotent), configures and builds fcv with the default preset (Release, Ninja).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default
