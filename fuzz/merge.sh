#!/usr/bin/env bash
# Merges fuzzing corpora back into one (docs/fuzzing.md §Corpora): libFuzzer's -merge=1 keeps, of the units in
# NEW..., those that add coverage to CORPUS, and writes them into CORPUS (created when missing). A merge that is
# interrupted resumes from its control file (CORPUS.merge-control) when run again with the same arguments.
#   fuzz/merge.sh TARGET CORPUS NEW [NEW...]
# TARGET is a libFuzzer binary of fuzz/build.sh. Prints one line: units before, units after, units offered.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "fcv: fuzz/merge.sh TARGET CORPUS NEW [NEW...]: a target, the corpus to merge into, at least one new corpus" >&2
  exit 2
fi
target=$1 corpus=$2
shift 2
[ -x "$target" ] || { echo "fcv: $target:0: not an executable libFuzzer target" >&2; exit 2; }
for d in "$@"; do [ -d "$d" ] || { echo "fcv: $d:0: not a directory" >&2; exit 2; }; done
mkdir -p "$corpus"
count() { find "$1" -maxdepth 1 -type f | wc -l; }
before=$(count "$corpus")
offered=0
for d in "$@"; do offered=$((offered + $(count "$d"))); done
log=$(mktemp)
trap 'rm -f "$log"' EXIT
# -merge_control_file: a killed merge continues where it stopped; the targets' record files stay off during a merge
if ! env -u FCV_FUZZ_RECORD "$target" -merge=1 -merge_control_file="$corpus.merge-control" -rss_limit_mb=4096 \
     "$corpus" "$@" >"$log" 2>&1; then
  tail -20 "$log" >&2
  echo "fcv: fuzz/merge.sh: $target -merge=1 failed" >&2
  exit 1
fi
rm -f "$corpus.merge-control"
echo "fuzz/merge.sh: $(basename "$target"): $before units before, $(count "$corpus") after, $offered offered"
