#!/usr/bin/env bash
# A bounded smoke of each libFuzzer target (default 25 s each, under 2 minutes in all): any crash, sanitizer report
# or exact-vs-exact disagreement exits non-zero. Expects fuzz/build.sh to have run (OUT as there).
set -euo pipefail
cd "$(dirname "$0")/.."
: "${OUT:=$PWD/build-fuzz/out}"
secs=${1:-25}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for t in fuzz_contacts_parser fuzz_planar_differential; do
  mkdir -p "$work/$t"
  python3 -c "import zipfile,sys; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])" "$OUT/${t}_seed_corpus.zip" "$work/$t"
  echo "fuzz/smoke.sh: $t for $secs s" >&2
  "$OUT/$t" -max_total_time="$secs" -rss_limit_mb=4096 -print_final_stats=1 "$work/$t" 2>"$work/$t.log" || {
    tail -40 "$work/$t.log" >&2
    exit 1
  }
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec" "$work/$t.log" | sed "s/^/  $t: /" >&2
done
