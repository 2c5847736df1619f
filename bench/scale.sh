#!/usr/bin/env bash
# Times foon-merge on synthetic corpora of 10^4, 10^5 and 10^6 units (files on disk, 20
# units a video), and prints the time, the peak memory and the growth exponent fitted
# between consecutive sizes.  Usage: bench/scale.sh BUILD_DIR
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
if [ ! -x /usr/bin/time ]; then
  echo "bench/scale.sh needs GNU time: apt-get install time" >&2
  exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '| units | files | foon-merge time | peak memory | growth exponent |\n|---:|---:|---:|---:|---:|\n'
previous_units=""
previous_time=""
for units in 10000 100000 1000000; do
  "$build/bench/foon-synthetic" "$units" "$work/$units"
  files=$(find "$work/$units" -name '*.txt' | wc -l)
  # foon-merge gets the files on its command line, as make would give them (short names:
  # 50,000 of them must fit in the argument list).
  (cd "$work/$units" && /usr/bin/time -f '%e %M' -o "$work/time" "$build/merger/foon-merge" -q ./*.txt -o "$work/out.txt")
  read -r seconds kilobytes <"$work/time"
  exponent="—"
  if [ -n "$previous_time" ]; then
    exponent=$(awk -v a="$previous_time" -v b="$seconds" -v m="$previous_units" -v n="$units" \
      'BEGIN { printf "%.2f", log(b / a) / log(n / m) }')
  fi
  printf '| %s | %s | %.2f s | %d MiB | %s |\n' "$units" "$files" "$seconds" $((kilobytes / 1024)) "$exponent"
  previous_units=$units
  previous_time=$seconds
  rm -rf "${work:?}/$units"
done
