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

    fcv campaign libfuzzer TARGET [FLAGS...] --executions N --checkpoint DIR --out DIR [--seed-corpus DIR] [--shards N]

runs a libFuzzer target (fuzz/build.sh) for N executions in all, in shards: shard K is one libFuzzer process of
-runs=ceil(N/shards) with -seed=K+1, starting from the seed corpus (--seed-corpus, read only) and writing its new units,
its record of float disagreements ($FCV_FUZZ_RECORD) and its statistics into the checkpoint; the merge joins the
shards' new units into OUT/corpus with libFuzzer's -merge=1, the records into OUT/records.txt (sorted, unique) and
the statistics into OUT/libfuzzer.json. A crash (a sanitizer report, or an exact path that disagrees with another:
the targets abort) fails its shard; its reproducer is kept in DIR/crashes/ and the campaign exits 1.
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


_STATS = ('number_of_executed_units', 'average_exec_per_sec', 'new_units_added', 'peak_rss_mb', 'slowest_unit_time_sec')


def libfuzzer_stats(log):
    """The -print_final_stats=1 lines of a libFuzzer log, as numbers."""
    out = {}
    for line in log.splitlines():
        if line.startswith('stat::'):
            k, _, v = line[6:].partition(':')
            if k in _STATS:
                out[k] = int(v.strip())
    return out


def run_libfuzzer_shard(target, flags, k, n, runs, checkpoint, seeds, original=None):
    """One libFuzzer shard, on a worker: its work directory is renamed into place when the target exited 0, and
    its statistics file, written last, marks it done."""
    import shutil
    final = os.path.join(checkpoint, shard_name(k, n))
    if os.path.exists(final):
        return k
    done_dir = os.path.join(checkpoint, 'shard-%d-of-%d.d' % (k, n))
    shutil.rmtree(done_dir, ignore_errors=True)  # renamed by a run killed before its statistics were written
    work = '%s.tmp-%d-%d' % (done_dir, os.getpid(), time.monotonic_ns())
    for d in ('corpus', 'art'):
        os.makedirs(os.path.join(work, d))
    env = _shard_env(original or {})
    env['FCV_FUZZ_RECORD'] = os.path.join(work, 'records.txt')
    cmd = [target, '-runs=%d' % runs, '-seed=%d' % (k + 1), '-print_final_stats=1', '-rss_limit_mb=4096',
           '-artifact_prefix=%s/' % os.path.join(work, 'art')] + list(flags) + [os.path.join(work, 'corpus')]
    cmd += list(seeds)
    t = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True, preexec_fn=_die_with_parent, env=env)
    seconds = time.monotonic() - t
    if r.returncode != 0:
        kept = os.path.join(checkpoint, 'crashes')
        os.makedirs(kept, exist_ok=True)
        for a in os.listdir(os.path.join(work, 'art')):
            shutil.copy(os.path.join(work, 'art', a), os.path.join(kept, 'shard-%d-%s' % (k, a)))
        with open(os.path.join(kept, 'shard-%d.log' % k), 'w') as f:
            f.write(r.stderr)
        shutil.rmtree(work, ignore_errors=True)
        raise RuntimeError('libfuzzer shard %d/%d: %s exited %d; reproducer and log in %s'
                           % (k, n, os.path.basename(target), r.returncode, kept))
    stats = libfuzzer_stats(r.stderr)
    stats.update(seconds=round(seconds, 3), runs=runs, seed=k + 1,
                 records=sum(1 for _ in open(env['FCV_FUZZ_RECORD'])) if os.path.exists(env['FCV_FUZZ_RECORD']) else 0)
    os.replace(work, done_dir)
    tmp = final + '.tmp-%d' % os.getpid()
    with open(tmp, 'w') as f:
        json.dump(stats, f, sort_keys=True)
        f.write('\n')
    os.replace(tmp, final)
    return k


def merge_libfuzzer(target, checkpoint, shards, seeds, out):
    """OUT/corpus (libFuzzer's -merge=1 of the seeds and every shard's new units), OUT/records.txt, OUT/libfuzzer.json;
    returns the summary."""
    corpus = os.path.join(out, 'corpus')
    os.makedirs(corpus, exist_ok=True)
    dirs = [os.path.join(checkpoint, 'shard-%d-of-%d.d' % (k, shards), 'corpus') for k in range(shards)]
    env = _shard_env(_ORIGINAL)
    env.pop('FCV_FUZZ_RECORD', None)
    r = subprocess.run([target, '-merge=1', '-rss_limit_mb=4096', '-merge_control_file=%s.merge-control' % corpus,
                        corpus] + list(seeds) + dirs, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        raise RuntimeError('libFuzzer -merge=1 of the shards exited %d: %s' % (r.returncode, r.stderr[-400:]))
    lines = set()
    stats = []
    for k in range(shards):
        rec = os.path.join(checkpoint, 'shard-%d-of-%d.d' % (k, shards), 'records.txt')
        if os.path.exists(rec):
            with open(rec) as f:
                lines.update(f)
        with open(os.path.join(checkpoint, shard_name(k, shards))) as f:
            stats.append(json.load(f))
    with open(os.path.join(out, 'records.txt'), 'w') as f:
        f.writelines(sorted(lines))
    execs = sum(s.get('number_of_executed_units', 0) for s in stats)
    secs = sum(s['seconds'] for s in stats)
    summary = {'target': os.path.basename(target), 'shards': shards, 'executions': execs,
               'shard_seconds': round(secs, 1), 'exec_per_sec_per_shard': round(execs / secs, 1) if secs else 0,
               'new_units': sum(s.get('new_units_added', 0) for s in stats),
               'corpus_units': len(os.listdir(corpus)), 'records': len(lines), 'crashes': 0,
               'peak_rss_mb': max((s.get('peak_rss_mb', 0) for s in stats), default=0)}
    with open(os.path.join(out, 'libfuzzer.json'), 'w') as f:
        json.dump(summary, f, indent=1, sort_keys=True)
        f.write('\n')
    return summary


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


def _run_shards(fn, fn_args, todo, shards, from_checkpoint, label, workers, scheduler, quiet):
    """fn(*fn_args, k) for the shards in todo, as Dask tasks, with progress; a failed shard raises its error."""
    if not todo:
        return
    start = time.monotonic()
    client, cluster = _client(workers, scheduler)
    try:
        if not quiet and client.dashboard_link and scheduler:
            sys.stderr.write('fcv campaign: dashboard %s\n' % client.dashboard_link)
        from dask.distributed import as_completed
        futures = [client.submit(fn, *fn_args(k), key='fcv-%s-shard-%d-of-%d' % (label, k, shards), pure=False,
                                 retries=1) for k in todo]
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


def _todo(checkpoint, shards):
    todo = [k for k in range(shards) if not os.path.exists(os.path.join(checkpoint, shard_name(k, shards)))]
    return todo, shards - len(todo)


def run(command, args, checkpoint, out, shards=DEFAULT_SHARDS, workers=2, scheduler=None, fcv=None, quiet=False,
        executions=None, corpus=None):
    """Runs (or resumes) the campaign; returns the merge's exit status (the command's own: gate 1 on a failed case)."""
    if command == 'libfuzzer':
        return run_libfuzzer(args, checkpoint, out, shards, workers, scheduler, quiet, executions, corpus)
    if command not in ('report', 'fuzz', 'gate'):
        raise CampaignError('a campaign is of report, fuzz, gate or libfuzzer, not %r' % command)
    if executions is not None or corpus is not None:
        raise CampaignError('--executions and --seed-corpus are for libfuzzer campaigns')
    if shards < 1:
        raise CampaignError('--shards is at least 1')
    fcv = fcv or os.environ.get('FCV_BIN') or 'fcv'
    for a in args:
        if a in ('--shard', '--partial', '--merge', '--out', '--json', '--junit', '--reproducers'):
            raise CampaignError('%s is the campaign\'s to give (the outputs go to --out DIR)' % a)
    _check_checkpoint(checkpoint, command, args, shards)
    todo, from_checkpoint = _todo(checkpoint, shards)
    ck = os.path.abspath(checkpoint)
    _run_shards(run_shard, lambda k: (fcv, command, args, k, shards, ck, _ORIGINAL), todo, shards, from_checkpoint,
                command, workers, scheduler, quiet)
    os.makedirs(out, exist_ok=True)
    files = [os.path.join(checkpoint, shard_name(k, shards)) for k in range(shards)]
    cmd, stdout_file = merge_command(fcv, command, args, files, out)
    if quiet:
        cmd.append('--quiet')
    if stdout_file is None:
        return subprocess.run(cmd, env=_shard_env(_ORIGINAL)).returncode
    with open(stdout_file, 'w') as f:
        return subprocess.run(cmd, stdout=f, env=_shard_env(_ORIGINAL)).returncode


def run_libfuzzer(args, checkpoint, out, shards, workers, scheduler, quiet, executions, corpus):
    """A libFuzzer campaign: ARGS are the target and its flags (docs/fuzzing.md §Campaigns)."""
    if not args or not os.access(args[0], os.X_OK) or os.path.isdir(args[0]):
        raise CampaignError('libfuzzer: the first argument is a libFuzzer target (fuzz/build.sh), not %r'
                            % (args[0] if args else ''))
    if not executions or executions < 1:
        raise CampaignError('libfuzzer: --executions N (N >= 1) is required')
    if shards < 1:
        raise CampaignError('--shards is at least 1')
    for a in args[1:]:
        if not a.startswith('-') or a.split('=')[0] in ('-runs', '-seed', '-artifact_prefix', '-merge', '-fork',
                                                         '-jobs', '-workers'):
            raise CampaignError('libfuzzer: %s is the campaign\'s to give (a shard is one process; the seeds are '
                                '--seed-corpus)' % a)
    if corpus is not None and not os.path.isdir(corpus):
        raise CampaignError('%s:0: --seed-corpus is not a directory' % corpus)
    target = os.path.abspath(args[0])
    seeds = [os.path.abspath(corpus)] if corpus else []
    runs = -(-executions // shards)
    # the targets' own settings ($FCV_FUZZ_WHOLE_MAX_CONTACTS, ...) are the client's, given to every shard wherever
    # its worker runs, and part of the campaign's identity
    settings = {k: v for k, v in sorted(os.environ.items()) if k.startswith('FCV_FUZZ_') and k != 'FCV_FUZZ_RECORD'}
    _check_checkpoint(checkpoint, 'libfuzzer', [os.path.basename(target)] + list(args[1:]) +
                      ['--executions', str(executions)] + (['--seed-corpus', seeds[0]] if seeds else []) +
                      ['env:%s=%s' % kv for kv in settings.items()], shards)
    todo, from_checkpoint = _todo(checkpoint, shards)
    ck = os.path.abspath(checkpoint)
    given = dict(_ORIGINAL, **settings)
    _run_shards(run_libfuzzer_shard, lambda k: (target, args[1:], k, shards, runs, ck, seeds, given), todo,
                shards, from_checkpoint, 'libfuzzer', workers, scheduler, quiet)
    os.makedirs(out, exist_ok=True)
    s = merge_libfuzzer(target, checkpoint, shards, seeds, out)
    print('fcv campaign libfuzzer: %s: %d executions in %d shards, %.0f exec/s per shard, %d new units, corpus %d '
          'units, %d recorded float disagreements (%s), no crash' % (
              s['target'], s['executions'], shards, s['exec_per_sec_per_shard'], s['new_units'], s['corpus_units'],
              s['records'], os.path.join(out, 'records.txt')))
    return 0


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, as every fcv usage error
        sys.stderr.write('fcv: campaign: %s (fcv campaign --help)\n' % message)
        sys.exit(2)


def main(argv=None):
    p = _Parser(prog='fcv campaign', description=__doc__.split('\n\n')[0], allow_abbrev=False)
    p.add_argument('command', choices=['report', 'fuzz', 'gate', 'libfuzzer'])
    p.add_argument('--checkpoint', required=True, help='the directory of the shards\' partial results')
    p.add_argument('--out', required=True, help='the directory of the merged outputs')
    p.add_argument('--shards', type=int, default=DEFAULT_SHARDS, help='shards of the campaign (default %(default)s)')
    p.add_argument('--workers', type=int, default=2, help='local Dask worker processes (default %(default)s)')
    p.add_argument('--scheduler', help='the address of an existing Dask scheduler (instead of a local cluster)')
    p.add_argument('--fcv', help='the fcv executable (default $FCV_BIN, else fcv on PATH)')
    p.add_argument('--quiet', action='store_true', help='no progress on stderr')
    p.add_argument('--executions', type=int, help='libfuzzer: executions of the whole campaign')
    p.add_argument('--seed-corpus', help='libfuzzer: the seed corpus directory (read only)')
    ns, rest = p.parse_known_args(argv)
    try:
        return run(ns.command, rest, ns.checkpoint, ns.out, ns.shards, ns.workers, ns.scheduler, ns.fcv, ns.quiet,
                   ns.executions, ns.seed_corpus)
    except CampaignError as e:
        sys.stderr.write('fcv: %s\n' % e)
        return 2
    except RuntimeError as e:
        sys.stderr.write('fcv: campaign: %s\n' % e)
        return 1


if __name__ == '__main__':
    from fcv import campaign  # the workers unpickle fcv.campaign.run_shard, not __main__'s
    sys.exit(campaign.main())
