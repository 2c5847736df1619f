#!/usr/bin/env bash
# A synthetic corpus through a pack: the merged FOON written as text, as JSON and as a pack;
# the pack written back as text and JSON gives the same bytes; foon-retrieve gives the
# same trees, by every method, from the pack and from the text.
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
for foon in universal.txt universal.foonpack; do
  "$retrieve" -q --foon "$foon" --kitchen kitchen.json --goals goals.json --max-depth 30 -o "trees-$foon" \
    --format json >/dev/null 2>&1
  # The time each search took differs from run to run; everything else must not.
  for tree in "trees-$foon"/*; do sed -i '/"seconds"/d' "$tree"; done
done
if diff -r trees-universal.txt trees-universal.foonpack >/dev/null; then
  echo "the same $(ls trees-universal.txt | wc -l) task trees from the pack as from the text"
else
  echo "the task trees from the pack differ from those from the text"
  diff -r trees-universal.txt trees-universal.foonpack | head -20
  failed=1
fi
[ "$(ls trees-universal.txt | wc -l)" -ge 5 ] || { echo "too few trees: nothing was compared"; failed=1; }
exit $failed
