#!/usr/bin/env bash
# Idempotent: installs every dependency of fcv from Debian packages and PyPI.
#   C++: CGAL, GMP (+gmpxx), MPFR, Eigen, GoogleTest, Boost, qhull (libqhull_r), CLI11, oneTBB, toml++ and
#        nlohmann/json (the gate's config), CMake, Ninja;
#        clang with libFuzzer and the sanitizers (fuzz/build.sh)
#   Python: a virtual environment in .venv with sympy, mpmath, numpy, scipy, matplotlib, pytest, cvxpy, clarabel,
#        PyYAML (the CI examples' tests), dask and distributed (fcv campaign), hypothesis (fcv.strategies),
#        nanobind and scikit-build-core (the Python module, python/module.cpp; `pip wheel . --no-build-isolation`)
#   headless Chromium (the test that opens report.html); GNU time (bench/bench_large_n.py reads peak memory)
# Safe to run again: apt-get and pip skip what is already there.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)

debs=(build-essential cmake ninja-build pkg-config
      libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libgtest-dev libboost-dev libqhull-dev
      libcli11-dev libtbb-dev libtomlplusplus-dev nlohmann-json3-dev
      libglpk-dev libppl-dev libcdd-dev libqsopt-ex-dev
      chromium-headless-shell
      clang libclang-rt-14-dev
      python3-venv python3-dev time)

missing=()
for p in "${debs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing Debian packages: ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

venv="$here/.venv"
if [ ! -x "$venv/bin/python" ]; then
  echo "install-deps: creating Python virtual environment $venv" >&2
  python3 -m venv "$venv"
fi
if ! "$venv/bin/python" -c "import sympy, mpmath, numpy, matplotlib, pytest, scipy, cvxpy, clarabel, yaml, dask, distributed, hypothesis, nanobind, scikit_build_core" 2>/dev/null; then
  echo "install-deps: installing Python packages into $venv" >&2
  "$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$here/scripts/requirements.txt"
fi
echo "install-deps: ok" >&2
