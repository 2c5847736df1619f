#!/usr/bin/env bash
# Runs one case of the bad-input corpus and checks what the tool says of it.
#
#   run_case.sh BUILD FORMAT/NAME.expected [LARGE]
#
# The input FORMAT/NAME sits beside the expected file, or (for the cases too large to keep)
# in LARGE/FORMAT/, where generate_large.py writes them. It is read by the tool of its
# format: text, json and pack by foon-merge, annotation by foon-annotate, kitchen by
# foon-retrieve (as --goals when NAME starts with "goals", else as --kitchen).
# The expected file holds "exit N" and then the tool's standard error, exactly. The run
# must also end within 20 s, stay under 4 GiB of address space (not under the sanitizers,
# which reserve far more), and write an output exactly when it succeeds.
# With UPDATE=1 the expected file is written instead.
set -u
build=$(cd "$1" && pwd)
expected=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
large=${3:-}
format=$(basename "$(dirname "$expected")")
name=$(basename "$expected" .expected)
here=$(cd "$(dirname "$0")" && pwd)
input="$(dirname "$expected")/$name"
[ -f "$input" ] || input="$large/$format/$name"
if [ ! -f "$input" ]; then
  echo "no input for $format/$name (beside the expected file, or in '$large/$format/')"
  exit 1
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$input" "$work/$name"
cd "$work" || exit 1
case $format in
  text | json | pack) command=("$build/merger/foon-merge" -q "$name" -o out.txt) output=out.txt ;;
  annotation) command=("$build/annotator/foon-annotate" "$name" -o out.txt) output=out.txt ;;
  kitchen)
    cp "$here/kitchen-fixture/"* .
    if [[ $name == goals* ]]; then lists=(--kitchen kitchen.yaml --goals "$name"); else lists=(--kitchen "$name" --goals goals.json); fi
    command=("$build/retriever/foon-retrieve" -q --foon foon.txt "${lists[@]}" -o out) output=out
    ;;
  *) echo "unknown format folder '$format'"; exit 1 ;;
esac

(
  [ "${FOON_SANITIZED:-0}" = 1 ] || ulimit -v $((4 * 1024 * 1024))
  exec timeout 20 "${command[@]}"
) >stdout 2>stderr </dev/null
status=$?
actual=$(printf 'exit %s\n%s' "$status" "$(cat stderr)")
if [ "${UPDATE:-0}" = 1 ]; then
  printf '%s\n' "$actual" >"$expected"
  exit 0
fi
failed=0
if [ "$status" = 124 ]; then
  echo "$format/$name: the tool took more than 20 s"
  failed=1
fi
if ! diff -u "$expected" <(printf '%s\n' "$actual"); then
  echo "$format/$name: what the tool said differs (expected first, actual second)"
  failed=1
fi
if [ "$status" = 0 ] && [ ! -e "$output" ]; then
  echo "$format/$name: the tool succeeded but wrote no output"
  failed=1
fi
if [ "$status" != 0 ] && [ -e "$output" ]; then
  echo "$format/$name: the tool failed but left an output"
  failed=1
fi
if ls "$work" | grep -q '\.tmp'; then
  echo "$format/$name: a temporary file was left behind"
  failed=1
fi
exit $failed
