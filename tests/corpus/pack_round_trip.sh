#!/usr/bin/env bash
# A synthetic corpus through a pack: the merged FOON written as text, as JSON and as a pack;
# the pack written back as text and JSON gives the same bytes; foon-retrieve gives the
# same trees, by every method, from the pack and from the JSON (and, their demonstrations
# aside, from the text).
#   pack_round_trip.sh FOON_SYNTHETIC FOON_MERGE FOON_RETRIEVE
set -u
synthetic=$(realpath "$1") merge=$(realpath "$2") retrieve=$(realpath "$3")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
"$synthetic" 20000 "$work/corpus" >/dev/null || exit 1
cd "$work/corpus" || exit 1
"$merge" -q ./video-*.txt -o universal.txt 2>/dev/null
"$merge" -q ./video-*.txt -o universal.json 2>/dev/null
"$merge" -q ./video-*.txt -o universal.foonpack 2>/dev/null
"$merge" -q universal.foonpack -o again.txt 2>/dev/null
"$merge" -q universal.foonpack -o again.json 2>/dev/null
for format in txt json; do
  if cmp -s "universal.$format" "again.$format"; then
    echo "text -> pack -> $format: the same $(wc -c <"universal.$format") bytes"
  else
    echo "text -> pack -> $format differs"
    failed=1
  fi
done
# A tree as compared: without the time its search took (it differs from run to run), and
# with or without its steps' demonstrations.
normalised() {  # normalised FOLDER OUT keep|drop
  mkdir -p "$2"
  for tree in "$1"/*; do
    /usr/bin/python3 -c 'import json, sys
tree = json.load(open(sys.argv[1]))
del tree["statistics"]["seconds"]
for unit in tree["units"]:
    if sys.argv[2] == "drop": del unit["demonstrations"]
print(json.dumps(tree, indent=2))' "$tree" "$3" >"$2/${tree##*/}" || failed=1
  done
}
same_trees() {  # same_trees FOLDER FOLDER WHAT
  if diff -r "$1" "$2" >/dev/null; then
    echo "the same $(ls "$1" | wc -l) task trees from $3"
  else
    echo "the task trees differ: $3"
    diff -r "$1" "$2" | head -20
    failed=1
  fi
}
for foon in universal.txt universal.json universal.foonpack; do
  "$retrieve" -q --foon "$foon" --kitchen kitchen.json --goals goals.json --max-depth 30 -o "trees-$foon" \
    --format json >/dev/null 2>&1
  normalised "trees-$foon" "kept/$foon" keep
  normalised "trees-$foon" "dropped/$foon" drop
done
# The pack and the JSON keep every demonstration of a unit (its videos and their times);
# the text has no room for them: its steps are seen in the text file itself.
same_trees kept/universal.json kept/universal.foonpack "the pack as from the JSON, demonstrations and all"
same_trees dropped/universal.txt dropped/universal.foonpack "the pack as from the text, demonstrations aside"
grep -q '"video": "https://example.org/' trees-universal.foonpack/* || { echo "no step was seen in a video"; failed=1; }
[ "$(ls trees-universal.txt | wc -l)" -ge 5 ] || { echo "too few trees: nothing was compared"; failed=1; }
exit $failed
