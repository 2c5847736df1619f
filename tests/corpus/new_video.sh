#!/usr/bin/env bash
# A video added as videos_annotations/README.md says, with a goal the kitchen cannot make:
# `make` (the pipeline) still exits 0, the goal is a row of its summary, and a line says
# what the kitchen lacks; the README's example output still holds, its numbers aside.
#   new_video.sh FOON_ANNOTATE FOON_MERGE FOON_RETRIEVE
set -u
annotate=$(realpath "$1") merge=$(realpath "$2") retrieve=$(realpath "$3")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$root/videos_annotations" "$work/corpus"
cat >"$work/corpus/french-omelette.yaml" <<'EOF'
video:
  id: french-omelette
  title: A French omelette
  source: https://www.youtube.com/watch?v=french-omelette
units:
  - motion: crack
    start: "0:05"
    end: "0:12"
    inputs:
      - object: egg
        in_motion: true
        states: [whole]
      - object: mixing bowl
        states: [empty]
    outputs:
      - object: egg
        states: [cracked, {in: mixing bowl}]
  - motion: fold
    start: "1:10"
    end: "1:20"
    inputs:
      - object: egg
        in_motion: true
        states: [cracked, {in: mixing bowl}]
      - object: plate
    outputs:
      - object: omelette
        goal: true
        states: [folded, {"on": plate}]
EOF
/usr/bin/python3 - "$work/corpus/goals.json" <<'EOF'
import json, sys
goals = json.load(open(sys.argv[1]))
goals.append({"label": "omelette", "states": ["folded"], "ingredients": [], "container": "plate"})
json.dump(goals, open(sys.argv[1], "w"), indent=1)
EOF
make -s -C "$root" BUILD="$work/build" CORPUS="$work/corpus" LABELS="$work/corpus/labels.yaml" \
  ANNOTATE="$annotate" MERGE="$merge" RETRIEVE="$retrieve" pipeline >"$work/make.txt" 2>&1
status=$?
failed=0
[ $status = 0 ] || { echo "make exited $status"; failed=1; }
grep -q '^omelette  *- ' "$work/make.txt" || { echo "the summary has no row for the omelette"; failed=1; }
grep -q '^omelette (.*): no tree: the kitchen lacks, and no unit makes, egg (whole)' "$work/make.txt" ||
  { echo "no line says what the omelette lacks"; failed=1; }
FOON_CORPUS="$work/corpus" "$root/tests/corpus/readme_example.sh" "$annotate" "$merge" "$retrieve" >"$work/readme.txt" 2>&1 ||
  { echo "the README's example no longer holds"; cat "$work/readme.txt"; failed=1; }
[ $failed = 0 ] && echo "a new video and an unmakeable goal: make exits 0, the goal's row and what it lacks printed"
[ $failed = 0 ] || cat "$work/make.txt"
exit $failed
