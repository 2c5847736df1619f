#!/usr/bin/env bash
# All or nothing: when one output of a run cannot be written, none is replaced. The output
# that fails is named under a regular file ("ro/..." where ro is a file), which no one can
# write under, root included; the others must be left as they were, standard output must
# get nothing, and no temporary file may stay. Each kind of output of foon-merge fails in
# turn, then a file of foon-annotate -d and of foon-retrieve -o.
#   all_or_nothing.sh FOON_ANNOTATE FOON_MERGE FOON_RETRIEVE
set -u
annotate=$(realpath "$1") merge=$(realpath "$2") retrieve=$(realpath "$3")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failed=0
fail() {
  echo "FAIL: $*"
  failed=1
}
tea=$root/examples/tea
printf 'not a folder\n' >ro

# expect_nothing_replaced NAME STDERR COMMAND...: COMMAND must exit 4 saying STDERR, write
# nothing to standard output, and leave every file under ok/ as it was ("old ...").
expect_nothing_replaced() {
  local name=$1 said=$2
  shift 2
  "$@" >stdout 2>stderr
  local status=$?
  [ "$status" = 4 ] || fail "$name: exit $status, not 4"
  [ "$(cat stderr)" = "$said" ] || fail "$name said: $(cat stderr)"
  [ -s stdout ] && fail "$name wrote to standard output"
  local file
  for file in ok/*; do
    grep -q '^old' "$file" || fail "$name replaced $file"
  done
  find . -name '*.tmp.*' | grep -q . && fail "$name left a temporary file: $(find . -name '*.tmp.*')"
  [ $failed = 0 ] && echo "$name: exit 4, nothing replaced"
}

mkdir ok && printf 'old universal FOON\n' >ok/main.txt
cannot='cannot create a temporary file beside it: Not a directory'
merge=("$merge" -q "$tea/foon.txt" -o - -o ok/main.txt)
expect_nothing_replaced "foon-merge -o ro/second.foonpack" \
  "foon-merge: error: cannot write ro/second.foonpack: $cannot" "${merge[@]}" -o ro/second.foonpack
expect_nothing_replaced "foon-merge --write-vocabulary-schema ro/schema.json" \
  "foon-merge: error: cannot write ro/schema.json: $cannot" "${merge[@]}" --write-vocabulary-schema ro/schema.json
expect_nothing_replaced "foon-merge --suggest-labels ro/suggested.yaml" \
  "foon-merge: error: cannot write ro/suggested.yaml: $cannot" "${merge[@]}" --suggest-labels ro/suggested.yaml
expect_nothing_replaced "foon-merge --write-index ro/index" \
  "foon-merge: error: cannot make the folder ro/index: Not a directory" "${merge[@]}" --write-index ro/index
# The index folder exists, one of its files cannot be made (a folder stands in its place).
mkdir -p index/FOON-motion_index.txt && printf 'old index\n' >ok/FOON-object_index.txt
expect_nothing_replaced "foon-merge --write-index with a file that cannot be written" \
  "foon-merge: error: cannot write index/FOON-motion_index.txt: it is a folder" "${merge[@]}" --write-index index
[ -e index/FOON-object_index.txt ] && fail "foon-merge --write-index wrote a file of the index"

# foon-annotate -d: the second video's file cannot be written, the first's stays.
mkdir subgraphs
printf 'old subgraph\n' >ok/boiled-macaroni.txt && cp ok/boiled-macaroni.txt subgraphs/
mkdir subgraphs/greek-salad.txt
expect_nothing_replaced "foon-annotate -d with a file that cannot be written" \
  "foon-annotate: error: cannot write subgraphs/greek-salad.txt: it is a folder" \
  "$annotate" -q "$root/videos_annotations/boiled-macaroni.yaml" "$root/videos_annotations/greek-salad.yaml" -d subgraphs
cmp -s subgraphs/boiled-macaroni.txt ok/boiled-macaroni.txt || fail "foon-annotate -d replaced the first video's file"

# foon-retrieve -o: one tree's file cannot be written, the other's stays.
mkdir -p trees/output_OPTIMAL_tea.txt && printf 'old tree\n' >trees/output_BFS_tea.txt && cp trees/output_BFS_tea.txt ok/
expect_nothing_replaced "foon-retrieve -o with a file that cannot be written" \
  "foon-retrieve: error: cannot write trees/output_OPTIMAL_tea.txt: it is a folder" \
  "$retrieve" -q --foon "$tea/foon.txt" --kitchen "$tea/kitchen.json" --goals "$tea/goals.json" \
  --method bfs --method optimal -o trees
cmp -s trees/output_BFS_tea.txt ok/output_BFS_tea.txt || fail "foon-retrieve replaced the first tree's file"
exit $failed
