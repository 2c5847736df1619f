#!/usr/bin/env bash
# The Makefile's hierarchical merge (batches, then a merge of the batches) must give the
# flat merge's universal FOON byte for byte, as text and as JSON with every unit's sources:
# on the videos that ship (batches of 5) and on the lab's 111 subgraphs (batches of 10).
# Its warnings of labels probably one, and its statistics (the last merge's --stats, which
# make prints), must be the flat merge's too, but for "files read": the batches keep their
# label census and their tallies (subgraphs, units read, duplicates removed, labels
# reconciled), and the last merge counts the whole run from them.
#   hierarchical_merge.sh FOON_ANNOTATE FOON_MERGE DATA_DIR
set -u
annotate=$1 merge=$2 data=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0

# same NAME FOLDER FLAT_ARGS...: FOLDER/universal.{txt,json} against a flat merge
same() {
  local name=$1 folder=$2
  shift 2
  "$merge" -q "$@" -o "$folder/flat.txt" 2>/dev/null && "$merge" -q "$@" -o "$folder/flat.json" 2>/dev/null
  local batches
  batches=$(ls "$folder"/batches/*.foonpack | wc -l)
  for format in txt json; do
    if cmp -s "$folder/flat.$format" "$folder/universal.$format"; then
      echo "$name: hierarchical ($batches batches) = flat, as $format ($(wc -c <"$folder/flat.$format") bytes)"
    else
      echo "$name: the hierarchical merge differs from the flat one, as $format"
      diff "$folder/flat.$format" "$folder/universal.$format" | head -20
      failed=1
    fi
  done
  [ "$batches" -gt 1 ] || { echo "$name: only $batches batch: nothing was tested"; failed=1; }
  # The warnings of labels probably one are the flat merge's, word for word: the batches
  # count the labels, and the last merge judges the whole run's counts. (Other warnings are
  # of each step's own reading: the batches warn of their files, the last merge rarely.)
  "$merge" -q "$@" -o "$folder/flat-warned.txt" 2>&1 | grep "are probably the same" >"$folder/flat.likely"
  grep "are probably the same" "$folder/make.log" >"$folder/universal.likely"
  if [ "$name" = "lab subgraphs" ] && [ ! -s "$folder/flat.likely" ]; then
    echo "$name: no warning of labels probably one to compare (the lab's files have 15)"
    failed=1
  elif cmp -s "$folder/flat.likely" "$folder/universal.likely"; then
    echo "$name: the $(wc -l <"$folder/flat.likely") warnings of labels probably one are the flat merge's"
  else
    echo "$name: the warnings of labels probably one differ from the flat merge's"
    diff "$folder/flat.likely" "$folder/universal.likely" | head -10
    failed=1
  fi
  local counts='^(subgraphs merged|units read|distinct units written|duplicates removed|labels reconciled):'
  "$merge" -q --stats "$@" -o "$folder/flat-again.txt" 2>&1 | grep -E "$counts" >"$folder/flat.stats"
  grep -A7 '^files read:' "$folder/make.log" | grep -E "$counts" >"$folder/universal.stats"
  if [ "$(wc -l <"$folder/flat.stats")" = 5 ] && cmp -s "$folder/flat.stats" "$folder/universal.stats"; then
    echo "$name: the statistics are the flat merge's: $(grep '^units read' "$folder/flat.stats")"
  else
    echo "$name: the statistics differ from the flat merge's"
    diff "$folder/flat.stats" "$folder/universal.stats"
    failed=1
  fi
}

mkdir -p "$work/shipped" "$work/lab"
make -s -C "$root" BUILD="$work/shipped" ANNOTATE="$annotate" MERGE="$merge" BATCH_SIZE=5 \
  "$work/shipped/universal.txt" "$work/shipped/universal.json" >/dev/null 2>"$work/shipped/make.log" ||
  { cat "$work/shipped/make.log"; exit 1; }
same "shipped videos" "$work/shipped" --labels "$root/videos_annotations/labels.yaml" "$work"/shipped/subgraphs/*.json

lab="$data/foon-lab/foon_api-FOON-111"
if [ ! -d "$lab" ]; then
  echo "the lab's subgraphs are not in $lab"
  [ "${FOON_REQUIRE_DATASET:-0}" = 1 ] && exit 1
  echo "skipped that part (set FOON_REQUIRE_DATASET=1 to fail instead)"
  exit $failed
fi
make -s -C "$root" BUILD="$work/lab" MERGE="$merge" BATCH_SIZE=10 LABELS= SUBGRAPH_DIR="$lab" \
  "$work/lab/universal.txt" "$work/lab/universal.json" >/dev/null 2>"$work/lab/make.log" ||
  { cat "$work/lab/make.log"; exit 1; }
same "lab subgraphs" "$work/lab" $(LC_ALL=C; printf '%s\n' "$lab"/*.txt)  # make's order: bytes
exit $failed
