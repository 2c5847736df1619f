#!/usr/bin/env bash
# The output README.md shows for `make` is what `make` prints: the pipeline is run on the
# shipped videos into a scratch build folder with the built tools, and the README's block
# (the one after "Besides the commands it runs") must appear in its output, line for line.
#   readme_example.sh FOON_ANNOTATE FOON_MERGE FOON_RETRIEVE
set -u
annotate=$1 merge=$2 retrieve=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

awk '/It prints the merge.s statistics/ {found = 1} found && /^```$/ {inside = !inside; if (!inside) exit; next}
     inside {print}' "$root/README.md" >"$work/readme.txt"
[ "$(wc -l <"$work/readme.txt")" -ge 10 ] || { echo "no example output found in README.md"; exit 1; }

make -s -C "$root" BUILD="$work/build" ANNOTATE="$annotate" MERGE="$merge" RETRIEVE="$retrieve" pipeline \
  >"$work/make.txt" 2>&1 || { cat "$work/make.txt"; exit 1; }
sed 's/ *$//' "$work/make.txt" >"$work/printed.txt"

# The README's lines, in order and one after the other, somewhere in what make printed.
first=$(head -1 "$work/readme.txt")
start=$(grep -nxF -- "$first" "$work/printed.txt" | head -1 | cut -d: -f1)
if [ -z "$start" ]; then
  echo "make did not print the README's first line: $first"
  cat "$work/make.txt"
  exit 1
fi
tail -n "+$start" "$work/printed.txt" | head -n "$(wc -l <"$work/readme.txt")" >"$work/same-part.txt"
if ! diff -u "$work/readme.txt" "$work/same-part.txt"; then
  echo "README.md's example output (first) differs from what make prints (second)"
  exit 1
fi
echo "README.md's example output is what make prints ($(wc -l <"$work/readme.txt") lines)"
