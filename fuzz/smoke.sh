#!/usr/bin/env bash
# A bounded smoke of each libFuzzer target (default 20 s each, under 2 minutes in all): any crash, sanitizer report
# or exact-vs-exact disagreement exits non-zero. Each run's corpus is then merged back with fuzz/merge.sh. Expects fuzz/build.sh to have run (OUT as there).
# fuzz_spatial_differential runs in libFuzzer's fork mode with a per-input timeout (FCV_SPATIAL_TIMEOUT seconds,
# default 2) whose timeouts are counted, not fatal: on a marginal grasp that it ends up leaving undecided, the
# certified oracle `complete` spends 3–15 s (40–200 s under the sanitizers); crashes stay fatal, including those of
# the seed pass (fork mode only records those, so the artifacts directory is checked). libFuzzer's timeout handler
# allocates inside a signal handler and can deadlock in ASan's allocator (seen once in ~50 timeouts), so the run
# also has an outer limit of SECONDS + 40 s; reaching it is reported, not a failure. (Its fork-mode scratch
# directory goes to the temporary directory too: TMPDIR.)
set -euo pipefail
cd "$(dirname "$0")/.."
: "${OUT:=$PWD/build-fuzz/out}"
secs=${1:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for t in fuzz_contacts_parser fuzz_planar_differential fuzz_planar_batch fuzz_spatial_differential; do
  mkdir -p "$work/$t" "$work/$t.art"
  python3 -c "import zipfile,sys; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])" "$OUT/${t}_seed_corpus.zip" "$work/$t"
  echo "fuzz/smoke.sh: $t for $secs s" >&2
  extra=()
  if [ "$t" = fuzz_spatial_differential ]; then
    extra=(-fork=1 -ignore_timeouts=1 -timeout="${FCV_SPATIAL_TIMEOUT:-2}")
  fi
  status=0
  guard=()
  [ "$t" = fuzz_spatial_differential ] && guard=(timeout -k 5 $((secs + 40)))
  TMPDIR="$work" "${guard[@]}" "$OUT/$t" -max_total_time="$secs" -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$work/$t.art/" "${extra[@]}" "$work/$t" 2>"$work/$t.log" || status=$?
  if [ "${#guard[@]}" -gt 0 ] && { [ "$status" -eq 124 ] || [ "$status" -eq 137 ]; }; then
    echo "  $t: stopped at the outer limit ($((secs + 40)) s): a fork-mode job hung; not a failure" >&2
    status=0
  fi
  if [ "$status" -ne 0 ] || compgen -G "$work/$t.art/crash-*" >/dev/null; then
    tail -40 "$work/$t.log" >&2
    cp "$work/$t.art"/crash-* . 2>/dev/null && echo "fuzz/smoke.sh: $t: reproducer(s) copied to $PWD" >&2
    exit 1
  fi
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|^#[0-9]+: cov:" "$work/$t.log" | tail -n 2 |
    sed "s/^/  $t: /" >&2 || true
  timeouts=$(compgen -G "$work/$t.art/timeout-*" | wc -l || true)
  [ "$timeouts" -eq 0 ] || echo "  $t: $timeouts input(s) over the per-input timeout (not a failure)" >&2
  # the run's corpus merged back into an empty one (fuzz/merge.sh, libFuzzer's -merge=1): it keeps some units
  merged=$(bash fuzz/merge.sh "$OUT/$t" "$work/$t.merged" "$work/$t")
  echo "  $merged" >&2
  [ "$(find "$work/$t.merged" -type f | wc -l)" -gt 0 ] || { echo "fuzz/smoke.sh: $t: the merge kept nothing" >&2; exit 1; }
done
