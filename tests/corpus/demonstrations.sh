#!/usr/bin/env bash
# Every step back to its video: the shipped annotations merged through make's batches, then
# task trees from the pack and from the JSON universal FOON, whose every step lists each
# video it was annotated in with its start and end and the annotation's line; the clips
# (CSV) hold the JSON's rows; a unit annotated in two videos lists both, in a flat merge
# and in a batched one alike; a hostile label and file name survive the CSV; and JSON ->
# pack -> JSON keeps every demonstration byte for byte.
#   demonstrations.sh FOON_ANNOTATE FOON_MERGE FOON_RETRIEVE
set -u
annotate=$(realpath "$1") merge=$(realpath "$2") retrieve=$(realpath "$3")
root=$(cd "$(dirname "$0")/../.." && pwd)
check="/usr/bin/python3 $root/tests/corpus/demonstrations.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0

# The shipped videos, as `make` merges them (batches of 5).
make -s -C "$root" BUILD="$work/shipped" ANNOTATE="$annotate" MERGE="$merge" BATCH_SIZE=5 \
  "$work/shipped/universal.txt" "$work/shipped/universal.json" >/dev/null 2>"$work/make.log" ||
  { cat "$work/make.log"; exit 1; }
for foon in universal.foonpack universal.json; do
  for format in json clips; do
    (cd "$root" && "$retrieve" -q --foon "$work/shipped/$foon" --kitchen videos_annotations/kitchen.json \
      --goals videos_annotations/goals.json --method optimal --format $format -o "$work/trees-$foon") 2>/dev/null
  done
  sed -i '/"seconds"/s/[0-9.e-]*$/0/' "$work/trees-$foon"/*.json
done
if diff -r "$work/trees-universal.foonpack" "$work/trees-universal.json" >/dev/null; then
  echo "the same $(ls "$work/trees-universal.json" | wc -l) trees and clips from the pack as from the JSON"
else
  echo "the trees from the pack differ from those from the JSON"
  diff -r "$work/trees-universal.foonpack" "$work/trees-universal.json" | head -20
  failed=1
fi
$check annotated "$root" "$work/trees-universal.foonpack"/*.json || failed=1
for tree in "$work/trees-universal.foonpack"/*.json; do
  $check clips "$tree" "${tree%.json}.clips.csv" >/dev/null || failed=1
done

# JSON -> pack -> JSON, byte for byte.
"$merge" -q "$work/shipped/universal.json" -o "$work/again.foonpack" &&
  "$merge" -q "$work/again.foonpack" -o "$work/again.json"
if cmp -s "$work/shipped/universal.json" "$work/again.json"; then
  echo "JSON -> pack -> JSON: the same $(grep -c '"at"' "$work/again.json") demonstrations, byte for byte"
else
  echo "JSON -> pack -> JSON differs"
  failed=1
fi

# One unit in two videos, at different times: both listed, flat and batched (one video a
# batch) alike. The second video's label holds a comma and quotes.
mkdir -p "$work/two"
video() {  # video ID START END LABEL
  cat <<EOF
video:
  id: $1
  source: https://example.org/$1.mp4
units:
  - motion: chop
    start: "$2"
    end: "$3"
    inputs:
      - object: onion
        states: [whole]
      - object: knife
    outputs:
      - object: onion
        states: [chopped]
  - motion: pour
    start: "1:10:00"
    end: "1:10:05"
    inputs:
      - object: onion
        states: [chopped]
      - object: $4
    outputs:
      - object: $4
        states: [{contains: [onion]}]
EOF
}
video first 0:12 0:41 bowl >"$work/two/first.yaml"
video second 1:02:05 1:02:20 "'salt, \"fine\" bowl'" >"$work/two/second.yaml"
make -s -C "$root" BUILD="$work/batched" CORPUS="$work/two" LABELS= ANNOTATE="$annotate" MERGE="$merge" \
  BATCH_SIZE=1 "$work/batched/universal.json" >/dev/null 2>"$work/make.log" || { cat "$work/make.log"; exit 1; }
"$merge" -q "$work/batched/subgraphs/first.json" "$work/batched/subgraphs/second.json" -o "$work/flat.json"
cat >"$work/chop.json" <<EOF
[
  {"video": "https://example.org/first.mp4", "video_id": "first", "start": "0:12", "end": "0:41",
   "start_s": 12.0, "end_s": 41.0, "at": "$work/two/first.yaml:5"},
  {"video": "https://example.org/second.mp4", "video_id": "second", "start": "1:02:05", "end": "1:02:20",
   "start_s": 3725.0, "end_s": 3740.0, "at": "$work/two/second.yaml:5"}
]
EOF
$check unit "$work/flat.json" chop "$work/chop.json" || failed=1
$check unit "$work/batched/universal.json" chop "$work/chop.json" || failed=1
if cmp -s "$work/flat.json" "$work/batched/universal.json"; then
  echo "flat and batched: the same universal FOON, demonstrations and all"
else
  echo "the batched merge differs from the flat one"
  failed=1
fi

# A file name with a comma and quotes, and the label above, through the clips of a whole
# FOON and of a tree. (A line break cannot be part of a FOON's label or file name: every
# reader and writer refuses it; the CSV quoting of one is a unit test.)
odd="$work/odd, \"name\".txt"
"$annotate" "$work/two/second.yaml" -o "$odd"  # the lab's text: its units are read where it is
"$merge" -q "$work/batched/subgraphs/first.json" "$odd" -o "$work/odd.json" -o "$work/odd.csv"
/usr/bin/python3 - "$work/odd.json" "$work/odd.csv" "$odd" <<'EOF' || failed=1
import csv, json, sys
foon = json.load(open(sys.argv[1]))
expected = [[str(n), unit["motion_node"]["motion_label"], seen["video"], seen["at"]]
            for n, unit in enumerate(foon["functional_units"], 1) for seen in unit["demonstrations"]]
rows = list(csv.reader(open(sys.argv[2], newline="")))
got = [[row[0], row[1], row[4], row[10]] for row in rows[1:]]
assert rows[0][0] == "unit" and got == expected, (rows, expected)
assert any(row[10].startswith(sys.argv[3] + ":") for row in rows), "the file name is not kept"
assert any('salt, "fine" bowl' in row[2] for row in rows), "the label is not kept"
print(f"clips of a whole FOON: {len(rows) - 1} rows, a hostile label and file name kept")
EOF
printf '[{"label": "salt, \\"fine\\" bowl", "states": [], "ingredients": ["onion"], "container": null}]\n' >"$work/goal.json"
printf '[{"label": "onion", "states": ["whole"], "ingredients": [], "container": null},
  {"label": "knife", "states": [], "ingredients": [], "container": null},
  {"label": "salt, \\"fine\\" bowl", "states": [], "ingredients": [], "container": null}]\n' >"$work/kitchen.json"
for format in json clips; do
  "$retrieve" -q --foon "$work/odd.json" --kitchen "$work/kitchen.json" --goals "$work/goal.json" --method optimal \
    --format $format -o "$work/odd-trees" 2>/dev/null
done
tree=$(ls "$work"/odd-trees/*.json)
$check clips "$tree" "${tree%.json}.clips.csv" || failed=1
exit $failed
