#!/usr/bin/env bash
# The annotations that ship validate with no error and no warning (notes of their new
# labels aside), their subgraphs merge
# with the corpus's reconciliation file, and most demo goals get an executable tree by
# every method: the pipeline `make` runs, end to end; and the committed vocabulary schema
# is theirs (`make` remakes it when the labels change).
# Usage: shipped_annotations.sh FOON-ANNOTATE FOON-MERGE FOON-RETRIEVE
set -euo pipefail
annotate=$1 merge=$2 retrieve=$3
corpus=$(cd "$(dirname "$0")/../../videos_annotations" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
videos=()
for file in "$corpus"/*.yaml; do
  [ "$(basename "$file")" = labels.yaml ] || videos+=("$file")
done
[ ${#videos[@]} -ge 12 ] || { echo "only ${#videos[@]} annotated videos"; exit 1; }
"$annotate" -d "$work/subgraphs" "${videos[@]}" 2>"$work/annotate.err"
if grep -v '^foon-annotate: note: [^ ]*: [0-9a]* new labels\{0,1\}, not used elsewhere in the corpus: ' "$work/annotate.err"; then exit 1; fi
"$merge" -q --labels "$corpus/labels.yaml" --stats=json "$work"/subgraphs/*.txt -o "$work/universal.txt" 2>"$work/stats.json"
grep -q '"duplicates_removed":[1-9]' "$work/stats.json" || { echo "merging removed no duplicate"; cat "$work/stats.json"; exit 1; }
grep -q '"labels_reconciled":[1-9]' "$work/stats.json" || { echo "nothing was reconciled"; exit 1; }
# Every goal is searched (exit 1: one has no executable tree, which a goal added that the
# kitchen cannot make may well have), and most goals get an executable tree by every method.
status=0
"$retrieve" -q --foon "$work/universal.txt" --kitchen "$corpus/kitchen.json" --goals "$corpus/goals.json" -o "$work/trees" \
  --summary >"$work/summary.txt" 2>"$work/retrieve.err" || status=$?
[ $status -le 1 ] || { cat "$work/retrieve.err"; exit 1; }
made=$(awk '/^goal / {on = 1; next} /^\(units/ {on = 0} on && !/[-!]/' "$work/summary.txt" | wc -l)
goals=$(grep -c '"label"' "$corpus/goals.json")
[ $((made * 2)) -gt "$goals" ] || { echo "only $made of $goals goals have an executable tree by every method"; cat "$work/summary.txt"; exit 1; }
# The committed vocabulary schema is the one these videos make (make vocabulary).
"$merge" -q "$work/universal.txt" --write-vocabulary-schema "$work/vocabulary.schema.json"
diff -u "$corpus/../schemas/vocabulary.schema.json" "$work/vocabulary.schema.json" ||
  { echo "schemas/vocabulary.schema.json is not the shipped videos' vocabulary: run make vocabulary"; exit 1; }
echo "${#videos[@]} videos: valid, merged, $made of $goals goals retrieved by every method, their vocabulary committed"
