#!/usr/bin/env bash
# Progress on standard error when it is a terminal, and nothing when it is not: the merge
# of the lab's 111 subgraphs and the reading of a large FOON, run under script(1) for a
# terminal, then with standard error to a file.
#   progress.sh FOON_MERGE FOON_RETRIEVE FOON_SYNTHETIC DATA_DIR
set -u
merge=$1 retrieve=$2 synthetic=$3 data=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
lab=$data/foon-lab/foon_api-FOON-111
if [ ! -d "$lab" ]; then
  echo "the lab's subgraphs are not in $lab"
  [ "${FOON_REQUIRE_DATASET:-0}" = 1 ] && exit 1
  exit 0
fi
count=$(ls "$lab"/*.txt | wc -l)

# On a terminal: the line for the last file, then the line cleared before the warnings.
script -qec "\"$merge\" -q \"$lab\"/*.txt -o \"$work/merged.txt\"" /dev/null >"$work/terminal.txt"
if grep -qaF $'\r'"foon-merge: $count/$count files (100%), " "$work/terminal.txt" &&
  grep -qaF $'\r\033[K'"foon-merge: warning: " "$work/terminal.txt"; then
  echo "merge on a terminal: progress shown, then cleared"
else
  echo "merge on a terminal: no progress line for $count files, or not cleared:"
  head -c 400 "$work/terminal.txt" | cat -v
  failed=1
fi
# Not a terminal: the warnings only.
"$merge" -q "$lab"/*.txt -o "$work/merged.txt" 2>"$work/log.txt"
if grep -qa $'\r' "$work/log.txt" || ! grep -q '^foon-merge: warning: ' "$work/log.txt"; then
  echo "merge to a file: progress written, or the warnings missing"
  failed=1
else
  echo "merge to a file: no progress, the warnings as ever"
fi

# Reading a large FOON (over 65,536 lines, when the reader reports) on a terminal.
"$synthetic" 20000 "$work/synthetic" >/dev/null
"$merge" -q "$work"/synthetic/video-*.txt -o "$work/universal.txt" 2>/dev/null
script -qec "\"$retrieve\" -q --foon \"$work/universal.txt\" --kitchen \"$work/synthetic/kitchen.json\" \
  --goals \"$work/synthetic/goals.json\" --method bfs -o \"$work/trees\"" /dev/null >"$work/read.txt"
if grep -qaE $'\r''foon-retrieve: reading [0-9.]+/[0-9.]+ MB \([0-9]+%\), [0-9,]+ units' "$work/read.txt"; then
  echo "retrieve on a terminal: reading progress shown"
else
  echo "retrieve on a terminal: no reading progress:"
  head -c 400 "$work/read.txt" | cat -v
  failed=1
fi
"$retrieve" -q --foon "$work/universal.txt" --kitchen "$work/synthetic/kitchen.json" \
  --goals "$work/synthetic/goals.json" --method bfs -o "$work/trees" 2>"$work/read-log.txt"
if [ -s "$work/read-log.txt" ]; then
  echo "retrieve to a file: it wrote something:"
  cat -v "$work/read-log.txt" | head -5
  failed=1
fi
exit $failed
