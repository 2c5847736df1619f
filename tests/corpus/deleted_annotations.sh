#!/usr/bin/env bash
# Every output of `make` is made of the annotations there are now. A symlinked annotation
# made to name another (older) file, then removed; an annotation deleted; one renamed:
# after each, `make pipeline`, and then build/universal.txt and universal.json are byte
# for byte the flat merge of the current annotations (annotated afresh), build/subgraphs/
# holds their subgraphs only, build/batches/ the batches of their number only, and no task
# tree cites what is gone; only what changed is redone (no video annotated again but the
# one changed, no merge when nothing changed). Batches of 6, so that the link's removal
# leaves a batch fewer, the two others unchanged.
#   deleted_annotations.sh FOON_ANNOTATE FOON_MERGE FOON_RETRIEVE
set -u
annotate=$(realpath "$1") merge=$(realpath "$2") retrieve=$(realpath "$3")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
corpus=$work/corpus build=$work/build
cp -r "$root/videos_annotations" "$corpus"
# An annotation kept elsewhere, linked in; its name sorts last, alone in the third batch.
mkdir "$work/elsewhere"
cat >"$work/elsewhere/yogurt-parfait.yaml" <<'EOF'
video:
  id: yogurt-parfait
  title: A yogurt parfait
  source: https://www.youtube.com/watch?v=yogurt-parfait
units:
  - motion: scoop
    start: "0:04"
    end: "0:15"
    inputs:
      - object: spoon
        in_motion: true
      - object: yogurt
        states: [{in: tub}]
      - object: drinking glass
        states: [empty]
    outputs:
      - object: yogurt
        goal: true
        states: [{in: drinking glass}]
      - object: spoon
EOF
ln -s ../elsewhere/yogurt-parfait.yaml "$corpus/yogurt-parfait.yaml"

# run: make pipeline, its commands in $work/make.txt
run() {
  make -C "$root" BUILD="$build" CORPUS="$corpus" LABELS="$corpus/labels.yaml" BATCH_SIZE=6 \
    ANNOTATE="$annotate" MERGE="$merge" RETRIEVE="$retrieve" pipeline >"$work/make.txt" 2>&1 ||
    { echo "make exited $?"; cat "$work/make.txt"; exit 1; }
}

# check WHAT GONE_ID GONE_FILE: the outputs are those of the current annotations, and none
# mentions the video GONE_ID or the annotation file GONE_FILE
check() {
  local what=$1 gone_id=$2 gone_file=$3 bad=0
  rm -rf "$work/expected" && mkdir -p "$work/expected/subgraphs"
  local videos=() name
  for file in $(LC_ALL=C; printf '%s\n' "$corpus"/*.yaml); do
    name=$(basename "$file" .yaml)
    [ "$name" = labels ] && continue
    videos+=("$name")
    "$annotate" --format json "$file" -o "$work/expected/subgraphs/$name.json" || exit 1
  done
  local inputs=("${videos[@]/#/$work/expected/subgraphs/}")
  inputs=("${inputs[@]/%/.json}")
  "$merge" -q --labels "$corpus/labels.yaml" "${inputs[@]}" \
    -o "$work/expected/universal.txt" || exit 1
  "$merge" -q --labels "$corpus/labels.yaml" "${inputs[@]}" \
    -o "$work/expected/universal.json" 2>/dev/null || exit 1
  for output in universal.txt universal.json; do
    cmp -s "$work/expected/$output" "$build/$output" ||
      { echo "$what: $output is not the merge of the ${#videos[@]} annotations there are"; bad=1; }
  done
  local want have
  want=$(for v in "${videos[@]}"; do printf '%s\n' "$v.json" "$v.txt"; done | LC_ALL=C sort)
  have=$(cd "$build/subgraphs" && ls | LC_ALL=C sort)
  [ "$want" = "$have" ] || { echo "$what: build/subgraphs/ holds other files than the annotations' subgraphs:"; \
    diff <(echo "$want") <(echo "$have"); bad=1; }
  want=$(seq 1 $(((${#videos[@]} + 5) / 6)) | sed 's/.*/batch-&.foonpack/')
  have=$(cd "$build/batches" && ls ./*.foonpack | sed 's|^\./||' | sort -V)
  [ "$want" = "$have" ] || { echo "$what: build/batches/ holds $(tr '\n' ' ' <<<"$have"), not $(tr '\n' ' ' <<<"$want")"; bad=1; }
  [ -n "$(ls "$build/trees"/*.plan.txt 2>/dev/null)" ] || { echo "$what: no plan in build/trees/"; bad=1; }
  if [ -n "$gone_id" ] && grep -qF -- "$gone_id" "$build/universal.json"; then
    echo "$what: build/universal.json still holds the video $gone_id"
    bad=1
  fi
  if [ -n "$gone_file" ] && grep -rlF "$gone_file" "$build/universal.json" "$build/trees" >"$work/citing.txt"; then
    echo "$what: still citing $gone_file: $(tr '\n' ' ' <"$work/citing.txt")"
    bad=1
  fi
  [ $bad = 0 ] && echo "$what: universal.txt, universal.json, subgraphs, batches and trees are the ${#videos[@]} annotations'"
  [ $bad = 0 ] || failed=1
}

# annotated COUNT WHAT: make ran foon-annotate COUNT times (two a video: text and JSON)
annotated() {
  local runs
  runs=$(grep -cF "$annotate" "$work/make.txt")
  [ "$runs" = "$1" ] || { echo "$2: foon-annotate ran $runs times, not $1"; failed=1; }
}

run
check "13 annotations" "" ""
grep -q '"yogurt-parfait"' "$build/universal.json" || { echo "the linked annotation was not merged"; failed=1; }
grep -q 'corpus/crushed-ice.yaml' "$build/trees/output_OPTIMAL_ice.plan.txt" ||
  { echo "the ice plan does not cite crushed-ice.yaml to begin with"; failed=1; }

# The link made to name another file, older than the subgraph (its time of 2001): the
# video is annotated again, from that file.
sed 's/motion: scoop/motion: spoon/' "$work/elsewhere/yogurt-parfait.yaml" >"$work/elsewhere/yogurt-parfait-2.yaml"
touch -d 2001-01-01 "$work/elsewhere/yogurt-parfait-2.yaml"
ln -sfn ../elsewhere/yogurt-parfait-2.yaml "$corpus/yogurt-parfait.yaml"
run
check "the link made to name another file" "" ""
annotated 2 "the link made to name another file"
grep -q '"spoon"' "$build/universal.json" || { echo "the linked file's motion is not in universal.json"; failed=1; }

rm "$corpus/yogurt-parfait.yaml"
batch1=$(stat -c %Y.%y "$build/batches/batch-1.foonpack")
run
check "the linked annotation removed" yogurt-parfait "corpus/yogurt-parfait.yaml"
annotated 0 "the linked annotation removed"
[ "$(stat -c %Y.%y "$build/batches/batch-1.foonpack")" = "$batch1" ] ||
  { echo "the linked annotation removed: the first batch, unchanged, was merged again"; failed=1; }

rm "$corpus/crushed-ice.yaml"
run
check "crushed-ice.yaml deleted" crushed-ice "corpus/crushed-ice.yaml"
annotated 0 "crushed-ice.yaml deleted"

mv "$corpus/greek-salad.yaml" "$corpus/salad-greek.yaml"
run
check "greek-salad.yaml renamed salad-greek.yaml" "" "corpus/greek-salad.yaml"
annotated 2 "greek-salad.yaml renamed"
grep -q 'corpus/salad-greek.yaml' "$build/trees/output_OPTIMAL_greek salad.plan.txt" ||
  { echo "the greek salad plan does not cite salad-greek.yaml"; failed=1; }

# Nothing changed: nothing annotated, nothing merged, no output of the merge rewritten.
before=$(cd "$build" && stat -c '%n %Y.%y' universal.* batches/* subgraphs/*)
run
annotated 0 "nothing changed"
if grep -F "$merge" "$work/make.txt"; then
  echo "nothing changed, and make merged again"
  failed=1
elif [ "$(cd "$build" && stat -c '%n %Y.%y' universal.* batches/* subgraphs/*)" != "$before" ]; then
  echo "nothing changed, and make rewrote some of the merge's files"
  failed=1
else
  echo "nothing changed: nothing annotated or merged"
fi
exit $failed
