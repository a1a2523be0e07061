#!/usr/bin/env bash
# The wheel of the package fcv (docs/python.md §Wheel), written to OUT (default dist/).
#   scripts/build_wheel.sh [OUT]                packs the module and the executable that scripts/build.sh built in
#                                               build/ (the same sources, compiled once; seconds)
#   scripts/build_wheel.sh --from-source [OUT]  compiles everything in scikit-build-core's own build tree, as
#                                               `pip install .` does (minutes)
set -euo pipefail
cd "$(dirname "$0")/.."
from_build=(-C "cmake.define.FCV_WHEEL_FROM_BUILD=$PWD/build")
if [ "${1:-}" = --from-source ]; then from_build=(); shift; fi
out="${1:-dist}"
exec .venv/bin/python -m pip wheel . --no-build-isolation --no-deps --disable-pip-version-check -q -w "$out" \
  "${from_build[@]}"
