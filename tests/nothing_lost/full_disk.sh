#!/usr/bin/env bash
# A full disk must give an error and leave the old output alone. The disk is a size limit
# on the files the tool may write (ulimit -f, as a quota or a full partition would stop
# it), so the test needs no mount. Each tool is checked: foon-merge and foon-annotate over
# an existing output, foon-retrieve into a folder of earlier trees.
#   full_disk.sh FOON_ANNOTATE FOON_MERGE FOON_RETRIEVE
set -u
annotate=$1 merge=$2 retrieve=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failed=0

# expect_full NAME OUTPUT COMPLETE COMMAND...: with a 1 KiB limit, COMMAND must exit 4,
# say why, and leave OUTPUT (a file or a folder) as it was, except for files that are
# whole: the same as in COMPLETE, the outputs of a run with no limit. No temporary file
# may stay.
expect_full() {
  local name=$1 output=$2 complete=$3
  shift 3
  (ulimit -f 1 && exec "$@") >stdout 2>stderr
  local status=$?
  if [ "$status" != 4 ]; then
    echo "$name: exit $status on a full disk, not 4"; cat stderr; failed=1
  fi
  if ! grep -q "error: cannot write .*: write: File too large" stderr; then
    echo "$name: the error does not say the write failed:"; cat stderr; failed=1
  fi
  local file
  while IFS= read -r file; do
    case $file in
      *old*) grep -q "^old" "$file" || { echo "$name: the old output $file changed"; failed=1; } ;;
      *) cmp -s "$file" "$complete/${file#"$output"}" || { echo "$name: $file is not whole"; failed=1; } ;;
    esac
  done < <(find "$output" -type f)
  if find . -name '*.tmp.*' | grep -q .; then
    echo "$name: a temporary file was left behind: $(find . -name '*.tmp.*')"; failed=1
  fi
  [ $failed = 0 ] && echo "$name: exit 4, '$(grep error: stderr | head -1)', old output intact"
}

videos=("$root"/videos_annotations/*.yaml)
for video in "${videos[@]}"; do
  [ "$(basename "$video")" = labels.yaml ] || "$annotate" "$video" -o "sub-$(basename "$video" .yaml).txt"
done
labels=(--labels "$root/videos_annotations/labels.yaml")
"$merge" -q "${labels[@]}" sub-*.txt -o merged.txt
printf 'old universal FOON\n' >old-universal.txt
expect_full foon-merge old-universal.txt . "$merge" -q "${labels[@]}" sub-*.txt -o old-universal.txt

printf 'old subgraph\n' >old-subgraph.txt
expect_full foon-annotate old-subgraph.txt . "$annotate" "$root/videos_annotations/greek-salad.yaml" -o old-subgraph.txt

lists=(--kitchen "$root/videos_annotations/kitchen.json" --goals "$root/videos_annotations/goals.json")
"$retrieve" -q --foon merged.txt "${lists[@]}" -o complete-trees >/dev/null 2>&1
mkdir trees && printf 'old tree\n' >trees/output_BFS_old.txt
expect_full foon-retrieve trees complete-trees "$retrieve" -q --foon merged.txt "${lists[@]}" -o trees
exit $failed
