"""Campaigns: one ``fcv report``, ``fcv fuzz`` or ``fcv gate`` run split into deterministic shards, run on Dask
workers, each shard's partial result checkpointed atomically, and merged into the single-process run's bytes
(docs/campaigns.md).

    fcv campaign report|fuzz|gate [ARGS...] --checkpoint DIR --out DIR [--shards N] [--workers N]
                 [--scheduler ADDRESS] [--quiet]

ARGS are the command's own options (for ``gate``: the config first); every shard and the merge get them
unchanged. The shards are ``fcv CMD ARGS --shard K/N --partial FILE``; the merge is ``fcv CMD ARGS --merge
FILE...`` with the outputs in --out. A shard's file appears in the checkpoint directory only when its run has
succeeded (written beside it, then renamed), so a campaign killed at any moment and started again with the same
directory runs only the shards that are missing; a shard of a worker that died is run again by Dask. The
checkpoint remembers the campaign (command, arguments, shard count): another campaign in the same directory is
refused.

Python use: ``fcv.campaign.run('fuzz', ['--count', '64'], checkpoint='ck', out='out', workers=2)`` returns the
merge's exit status.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import time

CHECKPOINT_FORMAT = 'fcv-campaign-checkpoint'
DEFAULT_SHARDS = 16
# distributed sets MALLOC_TRIM_THRESHOLD_=65536 for its workers (and in this process); glibc then trims after every
# free and fcv's GMP-heavy shards run 15-20 % slower. The shards get the value this process started with.
_MALLOC_VARS = ('MALLOC_TRIM_THRESHOLD_',)
_ORIGINAL = {k: os.environ.get(k) for k in _MALLOC_VARS}


class CampaignError(Exception):
    """A usage or input error: one line, exit status 2."""


def _die_with_parent():
    # the shard's fcv dies with the worker that started it (Linux: PR_SET_PDEATHSIG), so a killed worker leaves no
    # orphan computing a shard nobody will rename
    try:
        import ctypes
        ctypes.CDLL('libc.so.6', use_errno=True).prctl(1, signal.SIGKILL)
    except (OSError, AttributeError):
        pass


def shard_name(k, n):
    return 'shard-%d-of-%d.json' % (k, n)


def _shard_env(original):
    env = dict(os.environ)
    for k, v in original.items():
        if v is None:
            env.pop(k, None)
        else:
            env[k] = v
    return env


def run_shard(fcv, command, args, k, n, checkpoint, original=None):
    """One shard, on a worker: fcv writes its partial result beside the final name, renamed when fcv succeeded."""
    final = os.path.join(checkpoint, shard_name(k, n))
    if os.path.exists(final):
        return k
    tmp = '%s.tmp-%d-%d' % (final, os.getpid(), time.monotonic_ns())
    cmd = [fcv, command] + list(args) + ['--shard', '%d/%d' % (k, n), '--partial', tmp, '--quiet']
    r = subprocess.run(cmd, capture_output=True, text=True, preexec_fn=_die_with_parent,
                       env=_shard_env(original or {}))
    if r.returncode != 0:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        lines = [x for x in r.stderr.splitlines() if x.strip()]
        raise RuntimeError('shard %d/%d exited %d: %s' % (k, n, r.returncode, lines[-1] if lines else '(no message)'))
    os.replace(tmp, final)
    return k


def merge_command(fcv, command, args, files, out):
    """The merge's command line and the file its standard output goes to (None: the terminal)."""
    cmd = [fcv, command] + list(args) + ['--merge'] + files
    if command == 'report':
        return cmd + ['--out', out], None
    if command == 'fuzz':
        return cmd + ['--json', os.path.join(out, 'fuzz.json'),
                      '--reproducers', os.path.join(out, 'reproducers')], os.path.join(out, 'fuzz.txt')
    return cmd + ['--json', os.path.join(out, 'gate.json'), '--junit', os.path.join(out, 'junit.xml')], \
        os.path.join(out, 'gate.txt')


def _check_checkpoint(checkpoint, command, args, shards):
    os.makedirs(checkpoint, exist_ok=True)
    path = os.path.join(checkpoint, 'campaign.json')
    want = {'format': CHECKPOINT_FORMAT, 'version': 1, 'command': command, 'args': list(args), 'shards': shards}
    if os.path.exists(path):
        try:
            with open(path) as f:
                have = json.load(f)
        except (OSError, ValueError) as e:
            raise CampaignError('%s:1: not a campaign checkpoint (%s)' % (path, e))
        if have != want:
            raise CampaignError('%s:1: the checkpoint of another campaign (%s %s, %s shards); use another '
                                '--checkpoint directory' % (path, have.get('command'), ' '.join(have.get('args', [])),
                                                            have.get('shards')))
        return
    tmp = path + '.tmp-%d' % os.getpid()
    with open(tmp, 'w') as f:
        json.dump(want, f, indent=1)
        f.write('\n')
    os.replace(tmp, path)


def _client(workers, scheduler):
    from dask.distributed import Client, LocalCluster
    if scheduler:
        return Client(scheduler), None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                           silence_logs=50, death_timeout=30)
    return Client(cluster), cluster


def _progress(done, total, from_checkpoint, start, quiet):
    if quiet:
        return
    ran = done - from_checkpoint
    rate = ran / max(time.monotonic() - start, 1e-9)
    eta = (total - done) / rate if rate > 0 else float('nan')
    sys.stderr.write('fcv campaign: %d/%d shards (%d from the checkpoint), %.2f shards/s, ETA %s\n'
                     % (done, total, from_checkpoint, rate, '%.0f s' % eta if eta == eta else '?'))
    sys.stderr.flush()


def run(command, args, checkpoint, out, shards=DEFAULT_SHARDS, workers=2, scheduler=None, fcv=None, quiet=False):
    """Runs (or resumes) the campaign; returns the merge's exit status (the command's own: gate 1 on a failed case)."""
    if command not in ('report', 'fuzz', 'gate'):
        raise CampaignError('a campaign is of report, fuzz or gate, not %r' % command)
    if shards < 1:
        raise CampaignError('--shards is at least 1')
    fcv = fcv or os.environ.get('FCV_BIN') or 'fcv'
    for a in args:
        if a in ('--shard', '--partial', '--merge', '--out', '--json', '--junit', '--reproducers'):
            raise CampaignError('%s is the campaign\'s to give (the outputs go to --out DIR)' % a)
    _check_checkpoint(checkpoint, command, args, shards)
    todo = [k for k in range(shards) if not os.path.exists(os.path.join(checkpoint, shard_name(k, shards)))]
    from_checkpoint = shards - len(todo)
    start = time.monotonic()
    if todo:
        client, cluster = _client(workers, scheduler)
        try:
            if not quiet and client.dashboard_link and scheduler:
                sys.stderr.write('fcv campaign: dashboard %s\n' % client.dashboard_link)
            from dask.distributed import as_completed
            futures = [client.submit(run_shard, fcv, command, args, k, shards, os.path.abspath(checkpoint), _ORIGINAL,
                                     key='fcv-%s-shard-%d-of-%d' % (command, k, shards), pure=False, retries=1)
                       for k in todo]
            done = from_checkpoint
            _progress(done, shards, from_checkpoint, start, quiet)
            for f in as_completed(futures):
                f.result()
                done += 1
                _progress(done, shards, from_checkpoint, start, quiet)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    os.makedirs(out, exist_ok=True)
    files = [os.path.join(checkpoint, shard_name(k, shards)) for k in range(shards)]
    cmd, stdout_file = merge_command(fcv, command, args, files, out)
    if quiet:
        cmd.append('--quiet')
    if stdout_file is None:
        return subprocess.run(cmd, env=_shard_env(_ORIGINAL)).returncode
    with open(stdout_file, 'w') as f:
        return subprocess.run(cmd, stdout=f, env=_shard_env(_ORIGINAL)).returncode


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, as every fcv usage error
        sys.stderr.write('fcv: campaign: %s (fcv campaign --help)\n' % message)
        sys.exit(2)


def main(argv=None):
    p = _Parser(prog='fcv campaign', description=__doc__.split('\n\n')[0], allow_abbrev=False)
    p.add_argument('command', choices=['report', 'fuzz', 'gate'])
    p.add_argument('--checkpoint', required=True, help='the directory of the shards\' partial results')
    p.add_argument('--out', required=True, help='the directory of the merged outputs')
    p.add_argument('--shards', type=int, default=DEFAULT_SHARDS, help='shards of the campaign (default %(default)s)')
    p.add_argument('--workers', type=int, default=2, help='local Dask worker processes (default %(default)s)')
    p.add_argument('--scheduler', help='the address of an existing Dask scheduler (instead of a local cluster)')
    p.add_argument('--fcv', help='the fcv executable (default $FCV_BIN, else fcv on PATH)')
    p.add_argument('--quiet', action='store_true', help='no progress on stderr')
    ns, rest = p.parse_known_args(argv)
    try:
        return run(ns.command, rest, ns.checkpoint, ns.out, ns.shards, ns.workers, ns.scheduler, ns.fcv, ns.quiet)
    except CampaignError as e:
        sys.stderr.write('fcv: %s\n' % e)
        return 2
    except RuntimeError as e:
        sys.stderr.write('fcv: campaign: %s\n' % e)
        return 1


if __name__ == '__main__':
    from fcv import campaign  # the workers unpickle fcv.campaign.run_shard, not __main__'s
    sys.exit(campaign.main())
