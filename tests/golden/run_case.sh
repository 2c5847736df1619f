#!/usr/bin/env bash
# Runs one golden case of a tool's command line.
#
# CASE/cmd is run by bash in a scratch copy of CASE, with the tool's path in $TOOL; what it
# prints (its exit status, standard output and standard error) must equal CASE/expected.
# To record a new case: write cmd and its inputs, run this script with UPDATE=1, and read
# the expected file it writes before committing it.
set -u
case_dir=$1
export TOOL=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$case_dir"/. "$work"/
rm -f "$work/expected"
cd "$work" || exit 1
bash ./cmd >stdout 2>stderr </dev/null
status=$?
actual=$(printf 'exit: %s\n--- stdout\n%s\n--- stderr\n%s\n' "$status" "$(cat stdout)" "$(cat stderr)")
if [ "${UPDATE:-0}" = 1 ]; then
  printf '%s\n' "$actual" >"$case_dir/expected"
  exit 0
fi
if ! diff -u "$case_dir/expected" <(printf '%s\n' "$actual"); then
  echo "golden case $(basename "$case_dir") differs (expected first, actual second)"
  exit 1
fi
