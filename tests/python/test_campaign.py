"""Fuzz shards and campaigns (docs/campaigns.md, docs/sharding.md §Fuzz shards).

`fcv fuzz … --shard K/N --partial P` for every K, then `fcv fuzz … --merge P…` gives the unsharded campaign's table
and JSON byte for byte (--no-timing), planar (1, 3 and 7 shards, whole sets included) and spatial (2 shards).
`fcv campaign` runs the shards on a Dask LocalCluster with a checkpoint directory: killed three times at random
points (SIGKILL of a worker, then of the client), then run again with the same directory, it gives the
single-process run's bytes; report and gate campaigns likewise. Bad partials, bad flag mixes and another campaign's
checkpoint are one line, exit 2."""
import json
import os
import random
import signal
import subprocess
import sys
import time

import psutil
import pytest

from conftest import ROOT, run
from test_gate_shards import config as gate_config, outputs as gate_outputs
from test_report_shards import inputs as report_inputs

# the C++ methods only: the Python peers' start-up would dominate the run time
PLANAR = ['--count', '70', '--whole-sets', '2', '--whole-max-contacts', '8', '--seed', '5', '--no-timing', '--quiet',
          '--methods', 'naive,findints,qd,qhull-graspit']


def fuzz(fcv, *args):
    r = run(fcv, 'fuzz', *args)
    assert r.returncode == 0, r.stderr
    return r


def single(fcv, tmp_path, args, tag):
    js = tmp_path / (tag + '.json')
    r = fuzz(fcv, *args, '--json', js)
    return r.stdout, js.read_bytes()


def merged(fcv, tmp_path, args, n, tag):
    parts = []
    for k in range(n):
        p = tmp_path / ('%s-%d-of-%d.json' % (tag, k, n))
        fuzz(fcv, *args, '--shard', '%d/%d' % (k, n), '--partial', p)
        parts.append(p)
    random.Random(n).shuffle(parts)
    js = tmp_path / ('%s-merged-%d.json' % (tag, n))
    r = fuzz(fcv, *args, '--merge', *parts, '--json', js)
    return parts, (r.stdout, js.read_bytes())


def test_merged_fuzz_shards_are_the_unsharded_campaign(fcv, tmp_path):
    want = single(fcv, tmp_path, PLANAR, 'planar')
    assert 'whole-' in want[0] and b'"reproducers"' in want[1]
    # the merge of units is also the unsharded run's path: its sums are checked against each other here
    doc = json.loads(want[1])
    attributed = 0
    for c in doc['classes'] + doc['whole_sets']['classes']:
        assert c['sets'] > 0
        for m in c['methods']:
            assert m['faults'] == m['false_positive'] + m['false_negative']
            if 'attribution' in m:
                attributed += 1
                for kind in ('false_positive', 'false_negative'):
                    assert sum(m['attribution'][kind].values()) == m[kind], (c['name'], m['name'], kind)
    assert attributed > 0
    for n in (3, 7):
        parts, got = merged(fcv, tmp_path, PLANAR, n, 'planar')
        assert got == want, n
    # spatial: undecided grasps, μ and six numbers per contact in the reproducers
    spatial = ['--dim', '3', '--count', '1', '--seed', '3', '--no-timing', '--quiet', '--methods',
               'nsc-filter,linearized-4']
    want3 = single(fcv, tmp_path, spatial, 'spatial')
    assert b'"undecided"' in want3[1] and b'"mu"' in want3[1]
    assert merged(fcv, tmp_path, spatial, 2, 'spatial')[1] == want3
    # refusals: one line, exit 2
    bad = [
        (PLANAR + ['--merge', str(parts[0]), str(parts[1])], 'is missing'),
        (PLANAR + ['--merge'] + [str(p) for p in parts] + [str(parts[0])], 'is also in'),
        (['--count', '71', '--merge'] + [str(p) for p in parts], 'another campaign'),
        (PLANAR + ['--shard', '0/2'], '--shard K/N and --partial FILE go together'),
        (PLANAR + ['--shard', '0/2', '--partial', str(tmp_path / 'x.json'), '--json', str(tmp_path / 'y.json')],
         'not --json'),
        (['--seconds', '5', '--shard', '0/2', '--partial', str(tmp_path / 'x.json')], 'no shards'),
    ]
    for args, needle in bad:
        r = run(fcv, 'fuzz', *args)
        lines = [l for l in r.stderr.splitlines() if l.startswith('fcv:')]
        assert r.returncode == 2 and len(lines) == 1 and needle in lines[0], (args, r.stderr)


def campaign_cmd(fcv, command, args, ck, out, shards, workers=2):
    return [fcv, 'campaign', command, *map(str, args), '--checkpoint', str(ck), '--out', str(out),
            '--shards', str(shards), '--workers', str(workers), '--quiet']


def worker_processes(client):
    try:
        kids = psutil.Process(client.pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []
    out = []
    for p in kids:
        try:
            cmd = ' '.join(p.cmdline())
        except psutil.Error:
            continue
        if 'spawn_main' in cmd:  # a Dask worker process (its nanny lives in the client)
            out.append(p)
    return out


def kill_group(proc):
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()


def shards_done(ck):
    return len(list(ck.glob('shard-*-of-24.json')))


def wait_for(cond, seconds=120):
    deadline = time.monotonic() + seconds
    while not cond() and time.monotonic() < deadline:
        time.sleep(0.05)
    return cond()


def test_a_campaign_killed_three_times_gives_the_single_process_bytes(fcv, tmp_path):
    """Three times: start the campaign, SIGKILL one of its Dask workers a random moment after a shard has finished
    (its shard runs again), SIGKILL the client a random moment after the next one; then run it to the end."""
    args = ['--count', '512', '--whole-sets', '4', '--whole-max-contacts', '10', '--seed', '9', '--no-timing',
            '--methods', 'naive,findints,qd,qhull-graspit']
    want = single(fcv, tmp_path, args + ['--quiet'], 'whole')
    ck, out = tmp_path / 'ck', tmp_path / 'out'
    rnd = random.Random(20261218)
    killed = []
    for attempt in range(3):
        before = shards_done(ck)
        client = subprocess.Popen(campaign_cmd(fcv, 'fuzz', args, ck, out, 24), start_new_session=True,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            assert wait_for(lambda: shards_done(ck) > before or client.poll() is not None)
            time.sleep(rnd.uniform(0, 0.5))
            workers = worker_processes(client)
            assert workers and client.poll() is None, 'the campaign ended before its worker could be killed'
            rnd.choice(workers).kill()
            mid = shards_done(ck)
            assert wait_for(lambda: shards_done(ck) > mid or client.poll() is not None)
            time.sleep(rnd.uniform(0, 0.5))
            assert client.poll() is None, 'the campaign ended before its client could be killed'
            client.send_signal(signal.SIGKILL)
            killed.append(shards_done(ck))
        finally:
            kill_group(client)  # what the killed client leaves behind (its cluster) goes with the machine
    assert len(killed) == 3 and killed[-1] < 24, killed
    r = subprocess.run(campaign_cmd(fcv, 'fuzz', args, ck, out, 24), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    got = ((out / 'fuzz.txt').read_text(), (out / 'fuzz.json').read_bytes())
    assert got == want
    # the same directory again: nothing left to run, the same bytes
    r = subprocess.run(campaign_cmd(fcv, 'fuzz', args, ck, tmp_path / 'out2', 24), capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / 'out2' / 'fuzz.json').read_bytes() == want[1]


def test_report_and_gate_campaigns_are_the_single_process_runs(fcv, tmp_path):
    opts = report_inputs(tmp_path) + ['--no-pictures']
    whole = tmp_path / 'whole'
    r = run(fcv, 'report', *opts, '--out', whole)
    assert r.returncode == 0, r.stderr
    r = subprocess.run(campaign_cmd(fcv, 'report', opts, tmp_path / 'rck', tmp_path / 'rout', 3),
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    for name in ('report.md', 'report.json'):
        assert (tmp_path / 'rout' / name).read_bytes() == (whole / name).read_bytes(), name
    c = gate_config(tmp_path)
    gwhole = tmp_path / 'gwhole'
    gwhole.mkdir()
    r = run(fcv, 'gate', c, '--json', gwhole / 'gate.json', '--junit', gwhole / 'junit.xml', '--no-timing', '--quiet')
    assert r.returncode == 1, r.stderr  # the config's bound fails cases
    r = subprocess.run(campaign_cmd(fcv, 'gate', [c, '--no-timing'], tmp_path / 'gck', tmp_path / 'gout', 3),
                       capture_output=True, text=True)
    assert r.returncode == 1, r.stderr  # the gate's own exit status
    got = {k: v.replace(b'OUT', b'') for k, v in gate_outputs(tmp_path / 'gout').items() if k != 'gate.txt'}
    assert got == {k: v.replace(b'OUT', b'') for k, v in gate_outputs(gwhole).items()}
    # a usage error of the driver: one line, exit 2
    r = subprocess.run([str(fcv), 'campaign', 'bogus', '--checkpoint', str(tmp_path / 'x'), '--out',
                        str(tmp_path / 'y')], capture_output=True, text=True)
    assert r.returncode == 2 and r.stderr.count('\n') == 1 and r.stderr.startswith('fcv: campaign:'), r.stderr
    # another campaign in the same checkpoint directory
    r = subprocess.run(campaign_cmd(fcv, 'gate', [c], tmp_path / 'gck', tmp_path / 'gout', 3), capture_output=True,
                       text=True)
    assert r.returncode == 2 and r.stderr.count('fcv:') == 1 and 'another campaign' in r.stderr, r.stderr


TOY_TARGET = r'''
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
/* A toy libFuzzer target for the campaign machinery: it records every input that starts with 'R' (as the
   differential targets record float disagreements to $FCV_FUZZ_RECORD), tagged with $FCV_FUZZ_TOY_TAG when that
   is set (a target's own setting, as $FCV_FUZZ_WHOLE_MAX_CONTACTS), and crashes on the 8 bytes "BOOMBOOM",
   recognised by their hash only, so that libFuzzer's comparison tracing cannot find them. */
int LLVMFuzzerTestOneInput(const uint8_t* d, size_t n) {
  uint64_t h = 1469598103934665603ULL;
  for (size_t i = 0; i < n; ++i) h = (h ^ d[i]) * 1099511628211ULL;
  if (n == 8 && h == BOOM_HASH) abort();
  const char* rec = getenv("FCV_FUZZ_RECORD");
  if (rec && n >= 1 && d[0] == 'R') {
    const char* tag = getenv("FCV_FUZZ_TOY_TAG");
    FILE* f = fopen(rec, "a");
    fprintf(f, "%s %zu\n", tag ? tag : "R", n);
    fclose(f);
  }
  return 0;
}
'''


def toy_target(tmp_path):
    src, exe = tmp_path / 'toy.c', tmp_path / 'toy_fuzzer'
    src.write_text(TOY_TARGET)
    h = 1469598103934665603
    for b in b'BOOMBOOM':
        h = ((h ^ b) * 1099511628211) % 2**64
    r = subprocess.run(['clang', '-O1', '-fsanitize=fuzzer', '-DBOOM_HASH=%dULL' % h, str(src), '-o', str(exe)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return exe


def test_a_libfuzzer_campaign_shards_checkpoints_merges_and_keeps_crashes(fcv, tmp_path):
    exe = toy_target(tmp_path)
    seeds = tmp_path / 'seeds'
    seeds.mkdir()
    (seeds / 'a').write_bytes(b'R12')
    (seeds / 'b').write_bytes(b'xyz')
    ck, out = tmp_path / 'ck', tmp_path / 'out'
    args = ['campaign', 'libfuzzer', exe, '-max_len=16', '--executions', '30000', '--shards', '3', '--workers', '2',
            '--seed-corpus', seeds, '--checkpoint', ck, '--out', out, '--quiet']
    r = run(fcv, *args)
    assert r.returncode == 0, r.stderr
    summary = json.loads((out / 'libfuzzer.json').read_text())
    shards = [json.loads((ck / ('shard-%d-of-3.json' % k)).read_text()) for k in range(3)]
    assert [s['seed'] for s in shards] == [1, 2, 3] and all(s['runs'] == 10000 for s in shards)
    assert summary['executions'] == sum(s['number_of_executed_units'] for s in shards) >= 30000
    assert summary['crashes'] == 0 and summary['corpus_units'] >= 2 and 'no crash' in r.stdout
    records = (out / 'records.txt').read_text().splitlines()
    assert records == sorted(set(records)) and 'R 3' in records and summary['records'] == len(records)
    # a rerun finds every shard done: same outputs, no shard runs again
    before = {p: p.stat().st_mtime_ns for p in ck.glob('shard-*.json')}
    r = run(fcv, *args)
    assert r.returncode == 0, r.stderr
    assert {p: p.stat().st_mtime_ns for p in ck.glob('shard-*.json')} == before
    assert json.loads((out / 'libfuzzer.json').read_text())['executions'] == summary['executions']
    # the targets' own $FCV_FUZZ_* settings reach every shard, and are part of the campaign's identity
    env = dict(os.environ, FCV_FUZZ_TOY_TAG='T')
    tagged = [a if a != ck else tmp_path / 'ckt' for a in args]
    tagged = [a if a != out else tmp_path / 'outt' for a in tagged]
    r = run(fcv, *tagged, env=env)
    assert r.returncode == 0, r.stderr
    assert 'T 3' in (tmp_path / 'outt' / 'records.txt').read_text().splitlines()
    assert 'env:FCV_FUZZ_TOY_TAG=T' in json.loads((tmp_path / 'ckt' / 'campaign.json').read_text())['args']
    r = run(fcv, *tagged, env=dict(os.environ, FCV_FUZZ_TOY_TAG='U'))
    assert r.returncode == 2 and 'another campaign' in r.stderr, r.stderr
    # a crash fails the campaign, its reproducer kept; the flags the campaign gives itself are refused
    (seeds / 'c').write_bytes(b'BOOMBOOM')
    r = run(fcv, 'campaign', 'libfuzzer', exe, '--executions', '100', '--shards', '1', '--seed-corpus', seeds,
            '--checkpoint', tmp_path / 'ck2', '--out', tmp_path / 'out2', '--quiet')
    assert r.returncode == 1 and 'reproducer and log in' in r.stderr, r.stderr
    kept = list((tmp_path / 'ck2' / 'crashes').glob('shard-0-crash-*'))
    assert kept and kept[0].read_bytes() == b'BOOMBOOM'
    for bad in (['-runs=5'], ['-fork=2'], ['notaflag']):
        r = run(fcv, 'campaign', 'libfuzzer', exe, *bad, '--executions', '10', '--checkpoint', tmp_path / 'ck3',
                '--out', tmp_path / 'o3')
        assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    r = run(fcv, 'campaign', 'libfuzzer', exe, '--checkpoint', tmp_path / 'ck3', '--out', tmp_path / 'o3')
    assert r.returncode == 2 and '--executions' in r.stderr
