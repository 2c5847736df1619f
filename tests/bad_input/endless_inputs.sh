#!/usr/bin/env bash
# Inputs that never end (/dev/zero as a FOON, a kitchen, a labels file, an annotation, an
# index file, standard input) or that are larger than their limit are refused with exit 3
# and one diagnostic, instead of being read until memory runs out: at most 1 GiB is read
# from standard input, a pipe or a device, and a small input holds at most 64 MiB.
#   endless_inputs.sh FOON_ANNOTATE FOON_MERGE FOON_RETRIEVE
set -u
annotate=$(realpath "$1") merge=$(realpath "$2") retrieve=$(realpath "$3")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failed=0
tea=$root/examples/tea
foon_limit='holds more than 1 GiB, the most read from standard input, a pipe or a device (a larger FOON can be given as a file)'
small_limit='the file holds more than 64 MiB, the most this input may hold'

# expect NAME STDERR COMMAND...: exit 3, exactly STDERR, within the address space the
# bad-input corpus allows (not under the sanitizers, which reserve far more).
expect() {
  local name=$1 said=$2
  shift 2
  (
    [ "${FOON_SANITIZED:-0}" = 1 ] || ulimit -v $((4 * 1024 * 1024))
    exec timeout 120 "$@"  # a guard against a hang, not a measure of time
  ) >/dev/null 2>stderr </dev/zero
  local status=$?
  if [ "$status" != 3 ] || [ "$(cat stderr)" != "$said" ]; then
    echo "FAIL: $name: exit $status, and said:"
    cat stderr
    echo "instead of exit 3 and: $said"
    failed=1
  else
    echo "$name: exit 3, '$(cat stderr)'"
  fi
}

nothing='foon-merge: error: nothing written: 1 error(s)'
expect "foon-merge /dev/zero" "foon-merge: error: /dev/zero: the file $foon_limit
$nothing" "$merge" -q /dev/zero
expect "foon-merge - from /dev/zero" "foon-merge: error: <stdin>: standard input $foon_limit
$nothing" "$merge" -q -
expect "foon-retrieve --foon /dev/zero" "foon-retrieve: error: /dev/zero: the file $foon_limit" \
  "$retrieve" --foon /dev/zero --kitchen "$tea/kitchen.json" --goals "$tea/goals.json"
for list in kitchen goals motions utensils; do
  lists=(--kitchen "$tea/kitchen.json" --goals "$tea/goals.json")
  expect "foon-retrieve --$list /dev/zero" "foon-retrieve: error: /dev/zero: $small_limit" \
    "$retrieve" --foon "$tea/foon.txt" "${lists[@]}" "--$list" /dev/zero
done
expect "foon-merge --labels /dev/zero" "foon-merge: error: /dev/zero: $small_limit" \
  "$merge" -q --labels /dev/zero "$tea/foon.txt"
mkdir index && ln -s /dev/zero index/FOON-object_index.txt && : >index/FOON-state_index.txt && : >index/FOON-motion_index.txt
expect "foon-merge --index with /dev/zero" "foon-merge: error: index/FOON-object_index.txt: $small_limit" \
  "$merge" -q --index index "$tea/foon.txt"
expect "foon-annotate /dev/zero" "foon-annotate: error: /dev/zero: $small_limit" "$annotate" /dev/zero
# A regular file past the limit is refused by its size, before it is read.
truncate -s 65M big.json
expect "foon-retrieve a 65 MiB kitchen" "foon-retrieve: error: big.json: $small_limit" \
  "$retrieve" --foon "$tea/foon.txt" --kitchen big.json --goals "$tea/goals.json"
exit $failed
