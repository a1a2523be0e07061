#!/usr/bin/env python3
"""bench/bench_external.py — the external-method paths against the in-tree method, in the same run
(docs/external-methods.md; issue targets: the plugin within 1.5x of the in-tree `naive`, the subprocess protocol at
>= 5 M quadruples/s with the C++ reference client and >= 1 M/s with the Python numpy client).

All C(200,4) = 64,684,950 quadruples of corpus/2d/hexagon.contacts through one `fcv compare`:
  naive          the in-tree method (its whole-set run)
  naive-plugin   the same code behind the plugin ABI (build/libfcv_naive_plugin.so)
  cxx-client     bench/external_client.cpp over the subprocess protocol (include/fcv/client.hpp)
  py-client      examples/python-gate/predicate.py over the protocol (clients/python/fcv_client.py, numpy)
Prints each method's seconds (fcv's own per-method timing), quadruples/s, and the ratio to naive. Never asserts.
Usage: bench/bench_external.py [BUILD_DIR] [--threads N]
"""
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    build = Path(args[0]) if args else ROOT / "build"
    threads = []
    if "--threads" in sys.argv:
        threads = ["--threads", sys.argv[sys.argv.index("--threads") + 1]]
    py = os.environ.get("FCV_PYTHON", str(ROOT / ".venv" / "bin" / "python"))
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "c.json"
        cmd = [str(build / "fcv"), "compare", str(ROOT / "corpus/2d/hexagon.contacts"), "--methods", "naive",
               "--method", f"plugin:naive-plugin={build / 'libfcv_naive_plugin.so'}",
               "--method", f"cmd:cxx-client={build / 'fcv_external_client'}",
               "--method", f"cmd:py-client={py} {ROOT / 'examples/python-gate/predicate.py'}",
               "--quiet", "--json", str(out)] + threads
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        doc = json.loads(out.read_text())
    q = doc["queries"]
    ms = {m["name"]: m for m in doc["methods"]}
    base = ms["naive"]["seconds"]
    same = ms["naive"]["fc"] == ms["naive-plugin"]["fc"]
    print(f"bench_external: all {q} quadruples of {doc['input']['object']} (n = {doc['input']['n']})")
    print(f"{'method':<14} {'seconds':>9} {'quadruples/s':>14} {'ratio to naive':>15}")
    for name in ("naive", "naive-plugin", "cxx-client", "py-client"):
        s = ms[name]["seconds"]
        print(f"{name:<14} {s:9.3f} {q / s:14.3e} {s / base:15.2f}")
    print(f"naive-plugin FC count equals naive's: {same} ({ms['naive-plugin']['fc']})")
    print("targets: naive-plugin ratio <= 1.5; cxx-client >= 5e6 /s; py-client >= 1e6 /s")


if __name__ == "__main__":
    main()
