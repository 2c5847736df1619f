#!/usr/bin/env bash
# The scale report: reads, merges and retrieves synthetic FOONs of 10^4, 10^5 and 10^6
# units with the tools, measures each step's time and peak memory, fits the growth
# exponent, and writes docs/scale.dat, docs/scale.md (the table), docs/scale.png (the
# plot, with gnuplot) and the table into docs/performance.md between its scale-report
# markers.
#   bench/report.sh BUILD_DIR
#
# read:     foon-read over the corpus's files (one a video, 20 units each)
# merge:    foon-merge over the same files, to one universal FOON as text (and, timed
#           apart, as a pack file)
# retrieve: foon-retrieve --method optimal on that universal FOON, for the last unit's
#           output, from a kitchen of every object that no unit makes (the whole command:
#           reading the FOON and the kitchen included), from the pack and from the text
# search:   the optimal search alone, in process (Google Benchmark, the FOON read and
#           indexed outside the timing)
# bytes:    the compact FOON in memory, index included, a unit (foon-read --memory)
# text:     foon-read --no-index of the merged universal FOON's text, in MB/s
# Each size is measured with 1 thread and with 2 (-j of foon-merge and foon-retrieve; the
# read and the search alone have one thread either way), a row each.
# At 10^5 units it also times `make -j2 universal` (batches as packs, then their merge)
# against one flat merge of the same files to text.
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

threads_measured=(1 2)
for units in "${sizes[@]}"; do
  echo "$units units: generating" >&2
  corpus="$work/corpus-$units"
  "$build/bench/foon-synthetic" "$units" "$corpus"
  # Short names, as make would give them: 50,000 of them must fit in the argument list.
  (
    cd "$corpus"
    for threads in "${threads_measured[@]}"; do
      echo "$units units, $threads thread(s): read, merge, retrieve" >&2
      rm -f "$work"/{read,merge,merge_pack,retrieve_pack,retrieve,text}
      measure read "$build/bench/foon-read" ./video-*.txt
      measure merge "$build/merger/foon-merge" -j "$threads" -q ./video-*.txt -o universal.txt
      measure merge_pack "$build/merger/foon-merge" -j "$threads" -q ./video-*.txt -o universal.foonpack
      measure retrieve_pack "$build/retriever/foon-retrieve" -j "$threads" -q --foon universal.foonpack \
        --kitchen kitchen.json --goals goals.json --method optimal -o trees-pack
      measure retrieve "$build/retriever/foon-retrieve" -j "$threads" -q --foon universal.txt --kitchen kitchen.json \
        --goals goals.json --method optimal -o trees
      measure text "$build/bench/foon-read" --no-index universal.txt
      bytes=$("$build/bench/foon-read" --memory universal.txt | awk -F'bytes, ' '/a unit/ { split($2, a, " "); print a[1] }')
      text_mbps=$(awk -v size="$(stat -c %s universal.txt)" '{ printf "%.0f", size / 1e6 / $1 }' "$work/text")
      echo "$units $threads $(cat "$work/read") $(cat "$work/merge") $(cat "$work/retrieve") SEARCH" \
        "$(cat "$work/merge_pack") $(cat "$work/retrieve_pack") $bytes $text_mbps" >>"$work/rows"
    done
    if [ "$units" = 100000 ]; then
      echo "$units units: make -j2 universal against a flat merge" >&2
      mkdir -p videos && ln video-*.txt videos/  # the folder holds the merges' outputs too
      measure flat "$build/merger/foon-merge" -q ./video-*.txt -o flat.txt
      measure batched make -s -C "$root" -j2 BUILD="$corpus/make" MERGE="$build/merger/foon-merge" BATCH_SIZE=500 \
        LABELS= SUBGRAPH_DIR="$corpus/videos" "$corpus/make/universal.txt"
      cmp -s flat.txt "$corpus/make/universal.txt" || { echo "the batched merge differs from the flat one"; exit 1; }
    fi
  )
  rm -rf "$corpus"
done
echo "the optimal search alone" >&2
"$build/bench/foon_bench" --benchmark_filter='BM_RetrieveSyntheticOptimal' --benchmark_format=csv 2>/dev/null |
  awk -F, '/BM_RetrieveSyntheticOptimal\// { split($1, name, "/"); print $4 / 1000 }' >"$work/search"

{
  echo "# units threads read_s read_KiB merge_s merge_KiB retrieve_s retrieve_KiB search_s merge_pack_s merge_pack_KiB retrieve_pack_s retrieve_pack_KiB bytes_a_unit text_MBps"
  # The search alone, by size, into each of the size's rows.
  awk 'NR == FNR { search[NR] = $1; next } { if (!($1 in row)) row[$1] = ++n; sub("SEARCH", search[row[$1]]); print }' \
    "$work/search" "$work/rows"
} >"$docs/scale.dat"

# The least-squares slope of log(y) against log(units), over the rows of 2 threads: y grows
# as units^slope.
fit() {
  awk -v column="$1" '!/^#/ && $2 == 2 { x = log($1); y = log($column); n++; sx += x; sy += y; sxx += x * x; sxy += x * y }
    END { printf "%.2f", (n * sxy - sx * sy) / (n * sxx - sx * sx) }' "$docs/scale.dat"
}
{
  echo "| units | threads | read | merge to text | merge memory | merge to pack | retrieve from pack (optimal, whole command) | its memory | retrieve from text | its memory | optimal search alone | compact FOON a unit | read the merged text |"
  echo "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
  awk '!/^#/ { printf "| %d | %d | %.2f s | %.2f s | %d MiB | %.2f s | %.2f s | %d MiB | %.2f s | %d MiB | %.1f ms | %d B | %d MB/s |\n", $1, $2, $3, $5, $6 / 1024, $10, $12, $13 / 1024, $7, $8 / 1024, $9 * 1000, $14, $15 }' \
    "$docs/scale.dat"
  echo "| growth exponent (2 threads) | | $(fit 3) | $(fit 5) | $(fit 6) | $(fit 10) | $(fit 12) | $(fit 13) | $(fit 7) | $(fit 8) | $(fit 9) | | |"
  awk '{ printf "\nAt 10^5 units, `make -j2 universal` (batches of 500 as packs, then their merge): %.2f s; one flat merge of the same files to text: %.2f s.\n", $1, f }' \
    f="$(cut -d' ' -f1 "$work/flat")" "$work/batched"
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
plot "$docs/scale.dat" using 1:(\$2 == 2 ? \$3 : 1/0) with linespoints lw 2 title "read", \
     "" using 1:(\$2 == 2 ? \$5 : 1/0) with linespoints lw 2 title "merge (2 threads)", \
     "" using 1:(\$2 == 2 ? \$7 : 1/0) with linespoints lw 2 title "retrieve from text (optimal, command)", \
     "" using 1:(\$2 == 2 ? \$12 : 1/0) with linespoints lw 2 title "retrieve from pack (optimal, command)", \
     "" using 1:(\$2 == 2 ? \$9 : 1/0) with linespoints lw 2 title "optimal search alone", \
     "" using 1:(\$2 == 2 ? \$6/1024 : 1/0) axes x1y2 with linespoints dt 2 lw 2 title "merge memory (right)"
PLOT

# foon-retrieve against the plain Python search on the course's data, and the text reader
# in process on the course's FOON.txt.
if [ -d "$root/../shared/data/foon-assignment" ]; then
  echo >>"$docs/scale.md"
  "$build/bench/foon_bench" --benchmark_filter='BM_ReadAssignmentFoon$' --benchmark_repetitions=5 \
    --benchmark_format=csv 2>/dev/null | awk -F, '/_median"?,/ { printf "Read in process, the course'"'"'s FOON.txt (BM_ReadAssignmentFoon, median of 5): %.0f MB/s.\n", $6 / 1e6 }' \
    >>"$docs/scale.md"
  echo >>"$docs/scale.md"
  echo "On the course's data (FOON.txt, its kitchen and 5 goals, bfs, -o DIR): $("$root/bench/course_ratio.sh" "$build")." \
    >>"$docs/scale.md"
fi

# The table into docs/performance.md, between its markers.
python3 - "$docs/performance.md" "$docs/scale.md" <<'PY'
import sys
page, table = sys.argv[1], open(sys.argv[2]).read()
text = open(page).read()
begin, end = "<!-- scale-report:begin -->", "<!-- scale-report:end -->"
if begin not in text or end not in text:
    sys.exit("docs/performance.md has no scale-report markers")
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
open(page, "w").write(head + begin + "\n" + table + end + tail)
PY
cat "$docs/scale.md"
