"""The Python peers run as long-lived servers (peers/python_peer.hpp run_served_peer_script): one interpreter per
script and fcv run, the answers those of one process per call, a script without --serve still answering (one
process per call), and no server outliving fcv."""
import json
import os
import shutil
import sys

import psutil

from conftest import ROOT, run


def compare(fcv, tmp_path, tag, obj, methods, env):
    js = tmp_path / (tag + '.json')
    r = run(fcv, 'compare', obj, '--methods', methods, '--sample', '300', '--json', js, '--quiet', '--no-timing',
            env=env)
    assert r.returncode == 0, r.stderr
    return [{k: v for k, v in m.items() if 'seconds' not in k} for m in json.loads(js.read_text())['methods']]


def test_served_peers_answer_as_one_process_per_call(fcv, tmp_path):
    log = tmp_path / 'starts.txt'
    wrapper = tmp_path / 'python'
    wrapper.write_text('#!/bin/sh\necho "$$ $*" >> %s\nexec %s "$@"\n' % (log, sys.executable))  # $$: python's pid
    wrapper.chmod(0o755)
    scripts = tmp_path / 'scripts'
    shutil.copytree(ROOT / 'scripts', scripts)
    for name in ('peer_scipy_hull.py', 'peer_socp.py'):
        p = scripts / name
        text = p.read_text()
        assert "if sys.argv[1:] == ['--serve']:" in text
        p.write_text(text.replace("if sys.argv[1:] == ['--serve']:", 'if False:'))  # no server: one call each
    served_env = dict(os.environ, FCV_PYTHON=str(wrapper))
    plain_env = dict(served_env, FCV_SCRIPTS=str(scripts))
    for obj, methods, script in ((ROOT / 'corpus' / '2d' / 'hexagon.contacts', 'scipy-hull,naive', 'peer_scipy_hull'),
                                 (ROOT / 'corpus' / '3d' / 'cube.contacts', 'socp-float,nsc-filter', 'peer_socp')):
        log.write_text('')
        served = compare(fcv, tmp_path, 'served', obj, methods, served_env)
        starts = [l for l in log.read_text().splitlines() if script in l]
        assert len(starts) == 1 and starts[0].endswith('--serve'), starts
        assert not psutil.pid_exists(int(starts[0].split()[0])), 'a peer server outlived its fcv'
        log.write_text('')
        once = compare(fcv, tmp_path, 'once', obj, methods, plain_env)
        starts = [l for l in log.read_text().splitlines() if script in l]
        assert len(starts) == 2 and not starts[1].endswith('--serve'), starts  # the failed server, then one call
        assert served == once
