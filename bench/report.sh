#!/usr/bin/env bash
# The scale report: reads, merges and retrieves synthetic FOONs of 10^4, 10^5 and 10^6
# units with the tools, measures each step's time and peak memory, fits the growth
# exponent, and writes docs/scale.dat, docs/scale.md (the table), docs/scale.png (the
# plot, with gnuplot) and the table into README.md between its scale-report markers.
#   bench/report.sh BUILD_DIR
#
# read:     foon-read over the corpus's files (one a video, 20 units each)
# merge:    foon-merge over the same files, to one universal FOON
# retrieve: foon-retrieve --method optimal on that universal FOON, for the last unit's
#           output, from a kitchen of every object that no unit makes (the whole command:
#           reading the FOON and the kitchen included)
# search:   the optimal search alone, in process (Google Benchmark, the FOON read and
#           indexed outside the timing)
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
root=$(cd "$(dirname "$0")/.." && pwd)
docs="$root/docs"
mkdir -p "$docs"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sizes=(10000 100000 1000000)

# measure NAME COMMAND...: appends "seconds kilobytes" of one run to $work/NAME
measure() {
  local name=$1
  shift
  /usr/bin/time -f '%e %M' -o "$work/time" "$@" >/dev/null 2>"$work/stderr" || { cat "$work/stderr"; exit 1; }
  cat "$work/time" >>"$work/$name"
}

for units in "${sizes[@]}"; do
  echo "$units units: generating" >&2
  corpus="$work/corpus-$units"
  "$build/bench/foon-synthetic" "$units" "$corpus"
  # Short names, as make would give them: 50,000 of them must fit in the argument list.
  (
    cd "$corpus"
    echo "$units units: read, merge, retrieve" >&2
    measure read "$build/bench/foon-read" ./video-*.txt
    measure merge "$build/merger/foon-merge" -q ./video-*.txt -o universal.txt
    measure retrieve "$build/retriever/foon-retrieve" -q --foon universal.txt --kitchen kitchen.json \
      --goals goals.json --method optimal -o trees
  )
  rm -rf "$corpus"
done
echo "the optimal search alone" >&2
"$build/bench/foon_bench" --benchmark_filter='BM_RetrieveSyntheticOptimal' --benchmark_format=csv 2>/dev/null |
  awk -F, '/BM_RetrieveSyntheticOptimal\// { split($1, name, "/"); print $4 / 1000 }' >"$work/search"

{
  echo "# units read_s read_KiB merge_s merge_KiB retrieve_s retrieve_KiB search_s"
  paste -d' ' <(printf '%s\n' "${sizes[@]}") "$work/read" "$work/merge" "$work/retrieve" "$work/search"
} >"$docs/scale.dat"

# The least-squares slope of log(y) against log(units): y grows as units^slope.
fit() {
  awk -v column="$1" '!/^#/ { x = log($1); y = log($column); n++; sx += x; sy += y; sxx += x * x; sxy += x * y }
    END { printf "%.2f", (n * sxy - sx * sy) / (n * sxx - sx * sx) }' "$docs/scale.dat"
}
{
  echo "| units | read | merge | merge memory | retrieve (optimal, whole command) | retrieve memory | optimal search alone |"
  echo "|---:|---:|---:|---:|---:|---:|---:|"
  awk '!/^#/ { printf "| %d | %.2f s | %.2f s | %d MiB | %.2f s | %d MiB | %.3f s |\n", $1, $2, $4, $5 / 1024, $6, $7 / 1024, $8 }' \
    "$docs/scale.dat"
  echo "| growth exponent | $(fit 2) | $(fit 4) | $(fit 5) | $(fit 6) | $(fit 7) | $(fit 8) |"
} >"$docs/scale.md"

gnuplot <<PLOT
set terminal pngcairo size 900,560 font "sans,11"
set output "$docs/scale.png"
set title "FOON tools on synthetic FOONs (time and peak memory against units)"
set logscale xy
set xlabel "functional units"
set ylabel "seconds"
set y2label "peak memory (MiB)"
set logscale y2
set ytics nomirror
set y2tics
set key top left
set grid
plot "$docs/scale.dat" using 1:2 with linespoints lw 2 title "read", \
     "" using 1:4 with linespoints lw 2 title "merge", \
     "" using 1:6 with linespoints lw 2 title "retrieve (optimal, command)", \
     "" using 1:8 with linespoints lw 2 title "optimal search alone", \
     "" using 1:(\$5/1024) axes x1y2 with linespoints dt 2 lw 2 title "merge memory (right)"
PLOT

# The table into the README, between its markers.
python3 - "$root/README.md" "$docs/scale.md" <<'PY'
import sys
readme, table = sys.argv[1], open(sys.argv[2]).read()
text = open(readme).read()
begin, end = "<!-- scale-report:begin -->", "<!-- scale-report:end -->"
if begin not in text or end not in text:
    sys.exit("README.md has no scale-report markers")
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
open(readme, "w").write(head + begin + "\n" + table + end + tail)
PY
cat "$docs/scale.md"
