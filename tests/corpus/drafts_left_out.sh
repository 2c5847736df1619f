#!/usr/bin/env bash
# make leaves drafts out of the pipeline until they are complete: a draft that
# foon-annotate --segments wrote into the corpus gets no subgraph and is not merged (the
# merge still counts the corpus's other videos); once its todos and 'draft: true' are
# removed, the next make annotates and merges it.
#   drafts_left_out.sh FOON_ANNOTATE FOON_MERGE FOON_RETRIEVE
set -u
annotate=$(realpath "$1") merge=$(realpath "$2") retrieve=$(realpath "$3")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$root/videos_annotations" "$work/corpus"
videos=$(ls "$work/corpus"/*.yaml | grep -vc '/labels.yaml$')
cat >"$work/segments.csv" <<'CSV'
uid,participant_id,video_id,narration,start_timestamp,stop_timestamp,start_frame,stop_frame,verb,verb_class,noun,noun_class,all_nouns,all_noun_classes
0,P01,P01_01,open fridge,00:00:00.14,00:00:03.37,8,202,open,2,fridge,10,['fridge'],[10]
1,P01,P01_01,cut cucumber,00:01:02.37,00:01:10.00,3742,4200,cut,5,cucumber,90,['cucumber'],[90]
CSV
"$annotate" --segments "$work/segments.csv" -d "$work/corpus" 2>/dev/null || { echo "--segments failed"; exit 1; }
run_make() {
  make -s -C "$root" BUILD="$work/build" CORPUS="$work/corpus" LABELS="$work/corpus/labels.yaml" \
    ANNOTATE="$annotate" MERGE="$merge" RETRIEVE="$retrieve" pipeline >"$work/make.txt" 2>&1
}
failed=0
run_make || { echo "make with a draft in the corpus exited $?"; cat "$work/make.txt"; exit 1; }
[ -e "$work/build/subgraphs/P01_01.txt" ] && { echo "the draft was annotated"; failed=1; }
grep -qx "subgraphs merged: *$videos" "$work/make.txt" ||
  { echo "the merge did not count the corpus's $videos other videos alone"; failed=1; }
# Complete it: each unit's todo and the video's draft mark removed.
sed -i -e '/^  todo: /d' -e '/^  draft: true$/d' "$work/corpus/P01_01.yaml"
run_make || { echo "make with the draft completed exited $?"; cat "$work/make.txt"; exit 1; }
[ -e "$work/build/subgraphs/P01_01.txt" ] || { echo "the completed draft was not annotated"; failed=1; }
grep -qx "subgraphs merged: *$((videos + 1))" "$work/make.txt" ||
  { echo "the merge did not count the completed draft"; failed=1; }
[ $failed = 0 ] && echo "a draft is left out of make's pipeline, and taken once complete"
[ $failed = 0 ] || cat "$work/make.txt"
exit $failed
