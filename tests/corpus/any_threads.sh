#!/usr/bin/env bash
# -j N changes how fast, never what: foon-merge and foon-retrieve with 1, 2 and 8 threads
# must write the same bytes (every output, standard output, standard error, exit status).
#   merge:    a generated corpus (1,000 videos), with a malformed file and a misspelt
#             label among them, and the lab's 111 revised subgraphs; as text, JSON and a
#             pack, with --stats
#   retrieve: the course's data, every method, its five goals, trees written to a folder
#   any_threads.sh FOON_MERGE FOON_RETRIEVE FOON_SYNTHETIC DATA_DIR
set -u
merge=$1 retrieve=$2 synthetic=$3 data=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0

# same NAME DIR: DIR/j1 against DIR/j2 and DIR/j8, whole trees of files
same() {
  local name=$1 dir=$2
  for j in 2 8; do
    if diff -r "$dir/j1" "$dir/j$j" >"$work/diff"; then
      echo "$name: -j $j = -j 1 ($(find "$dir/j1" -type f | wc -l) files, $(find "$dir/j1" -type f -exec cat {} + | wc -c) bytes)"
    else
      echo "$name: -j $j differs from -j 1"
      head -20 "$work/diff"
      failed=1
    fi
  done
}

# merge_with NAME FILE...: the merge of FILE... by 1, 2 and 8 threads, in $work/NAME/jN
merge_with() {
  local name=$1
  shift
  for j in 1 2 8; do
    local out="$work/$name/j$j"
    mkdir -p "$out"
    "$merge" -j "$j" --stats "$@" -o "$out/universal.txt" -o "$out/universal.json" -o "$out/universal.foonpack" \
      >"$out/stdout" 2>"$out/stderr"
    echo "exit $?" >"$out/status"
  done
  same "merge of $name" "$work/$name"
}

"$synthetic" 20000 "$work/corpus" >/dev/null
sed -i '0,/^O\t/s/^O\t\([a-z]*\)/O\t\1x/' "$work/corpus/video-700.txt"  # a label spelt two ways
merge_with generated "$work"/corpus/video-*.txt
grep -q "^distinct units written:" "$work/generated/j1/stderr" && [ -s "$work/generated/j1/universal.foonpack" ] ||
  { echo "the generated corpus's merge wrote nothing"; failed=1; }
# A malformed file among them: the same diagnostics, in the same order, and nothing written.
printf '//\nO\tegg\t0\nS\twhole\nM\tcrack\nthis line is no FOON line\n//\n' >"$work/corpus/video-500.txt"
merge_with "generated, one file malformed" "$work"/corpus/video-*.txt
grep -q "video-500.txt:5" "$work/generated, one file malformed/j1/stderr" ||
  { echo "the malformed file was not reported"; failed=1; }

revised="$data/foon-lab/task-tree-generation/subgraphs/TXT"
course="$data/foon-assignment"
if [ ! -d "$revised" ] || [ ! -d "$course" ]; then
  echo "the public data is not in $data"
  [ "${FOON_REQUIRE_DATASET:-0}" = 1 ] && exit 1
  echo "skipped that part (set FOON_REQUIRE_DATASET=1 to fail instead)"
  exit $failed
fi
merge_with "the 111 revised subgraphs" "$revised"/*.txt
grep -q "^units read: *2488$" "$work/the 111 revised subgraphs/j1/stderr" ||
  { echo "the revised subgraphs' merge read other than 2,488 units"; failed=1; }

for j in 1 2 8; do
  out="$work/retrieve/j$j"
  mkdir -p "$out"
  "$retrieve" -j "$j" --foon "$course/FOON.txt" --kitchen "$course/kitchen.json" --goals "$course/goal_nodes.json" \
    --motions "$course/motion.txt" --utensils "$course/utensils.txt" --summary -o "$out/trees" \
    >"$out/stdout" 2>"$out/stderr"
  echo "exit $?" >"$out/status"
done
trees=$(ls "$work/retrieve/j1/trees" | wc -l)
[ "$trees" = 30 ] || { echo "retrieve wrote $trees files, not the 30 of 5 goals by 6 methods (optimal's and knuth's for whipped cream say there is no tree)"; failed=1; }
same "retrieval on the course's data, every method" "$work/retrieve"
exit $failed
