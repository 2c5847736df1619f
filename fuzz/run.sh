#!/usr/bin/env bash
# Runs each libFuzzer target for SECONDS (default 60) on seeds taken from the tests and the
# corpus; fails on the first crash, hang (10 s an input) or runaway memory, leaving the
# input that did it in BUILD/fuzz-findings/. Usage: fuzz/run.sh BUILD [SECONDS]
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
  local n=0
  for file in "$@"; do
    [ -f "$file" ] && cp "$file" "$work/seeds-$target/$((n++))"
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
seed pack "$work/packs"/pack/* "$root"/fuzz/regressions/pack/*
for target in text_reader json_reader annotation kitchen pack; do
  echo "fuzzing $target for $seconds s"
  "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/fuzz-findings/$target-" "$work/corpus-$target" "$work/seeds-$target" 2>"$work/$target.log" ||
    { tail -40 "$work/$target.log"; echo "fuzz_$target found a problem: see $build/fuzz-findings/"; exit 1; }
  grep -E 'stat::number_of_executed_units' "$work/$target.log" || true
done
echo "5 fuzz targets ran $seconds s each: no crash, hang or leak"
