#!/usr/bin/env bash
# Runs each libFuzzer target for SECONDS (default 60) on its kept corpus (fuzz/corpus/TARGET),
# its fixed findings (fuzz/regressions/TARGET) and seeds taken from the tests; fails on the
# first crash, hang (10 s an input) or runaway memory, leaving the input that did it in
# BUILD/fuzz-findings/. With KEEP_CORPUS=1, a clean run merges what it found that reaches
# new code into fuzz/corpus/TARGET (libFuzzer's -merge=1 keeps the smallest inputs that
# cover it), to be committed. Usage: fuzz/run.sh BUILD [SECONDS]
set -euo pipefail
build=$1
seconds=${2:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
work="$build/fuzz-work"
rm -rf "$work"
mkdir -p "$work" "$build/fuzz-findings"
seed() {  # seed TARGET FILE...
  local target=$1
  shift
  mkdir -p "$work/seeds-$target" "$work/corpus-$target"
  local n
  n=$(ls "$work/seeds-$target" | wc -l)
  for file in "$@"; do
    if [ -f "$file" ]; then cp "$file" "$work/seeds-$target/$((n++))"; fi
  done
}
bad="$root/tests/bad_input"
seed text_reader "$root"/tests/golden/merge/*/*.txt "$root"/tests/golden/retrieve/*/foon.txt "$bad"/text/*[^d]
seed json_reader "$root"/tests/golden/retrieve/*/*.json "$root"/tests/unit/*.cc "$bad"/json/*[^d]
seed annotation "$root"/tests/golden/annotate/*/video.yaml "$root"/videos_annotations/*.yaml "$bad"/annotation/*[^d]
seed kitchen "$root"/tests/golden/retrieve/*/kitchen.json "$root"/tests/golden/retrieve/*/goals.json \
  "$root"/tests/golden/retrieve/yaml-kitchen/kitchen.yaml "$root"/videos_annotations/kitchen.json "$bad"/kitchen/*[^d]
# Pack seeds: the bad-input corpus's packs (binary, made by this toolchain, so made here).
"$build/make_bad_packs" "$work/packs"
seed pack "$work/packs"/pack/*
# Label seeds: the judged pairs, one pair a file ("label<LF>label").
mkdir -p "$work/label-pairs"
grep -v '^#' "$root/tests/data/lab-label-pairs.tsv" | cut -f2,3 | tr '\t' '\n' | split -l 2 - "$work/label-pairs/pair-"
seed labels "$work/label-pairs"/*
targets=${FUZZ_TARGETS:-"text_reader json_reader annotation kitchen pack pack_structure labels"}  # FUZZ_TARGETS picks some
for target in $targets; do
  seed "$target" "$root"/fuzz/corpus/"$target"/* "$root"/fuzz/regressions/"$target"/*
done
for target in $targets; do
  echo "fuzzing $target for $seconds s"
  "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/fuzz-findings/$target-" "$work/corpus-$target" "$work/seeds-$target" 2>"$work/$target.log" ||
    { tail -40 "$work/$target.log"; echo "fuzz_$target found a problem: see $build/fuzz-findings/"; exit 1; }
  grep -E 'stat::number_of_executed_units' "$work/$target.log" || true
  if [ "${KEEP_CORPUS:-0}" = 1 ]; then
    # Merged into a copy of the seeds, so that only inputs reaching code the seeds do not
    # are kept; libFuzzer names each by its SHA-1, the seeds keep their numbers.
    kept="$root/fuzz/corpus/$target"
    mkdir -p "$kept"
    before=$(ls "$kept" | wc -l)
    rm -rf "$work/merge-$target"
    cp -r "$work/seeds-$target" "$work/merge-$target"
    "$build/fuzz/fuzz_$target" -merge=1 -timeout=10 -rss_limit_mb=2048 "$work/merge-$target" \
      "$work/corpus-$target" 2>>"$work/$target.log"
    find "$work/merge-$target" -type f -regextype posix-extended -regex '.*/[0-9a-f]{40}' -exec cp {} "$kept/" \;
    echo "fuzz/corpus/$target: $before -> $(ls "$kept" | wc -l) inputs"
  fi
done
echo "fuzz targets ($targets) ran $seconds s each: no crash, hang or leak"
