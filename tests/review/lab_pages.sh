#!/usr/bin/env bash
# The lab's 111 revised subgraphs, imported into annotations, each make a review page with
# its subgraph drawn, one motion node a unit; but 0018, whose unit without an output no
# annotation can hold: its page lists that error.
# Usage: lab_pages.sh FOON-ANNOTATE DATA-DIR
set -euo pipefail
annotate=$1
folder=$2/foon-lab/task-tree-generation/subgraphs/TXT
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/yaml" "$work/pages"
count=0
for file in "$folder"/*.txt; do
  name=$(basename "$file" .txt)
  "$annotate" --import "$file" -o "$work/yaml/$name.yaml" 2>/dev/null
  count=$((count + 1))
done
[ "$count" -eq 111 ] || { echo "$count subgraphs, not 111"; exit 1; }
"$annotate" --format html -d "$work/pages" "$work"/yaml/*.yaml 2>"$work/annotate.err" || true
if grep ': error:' "$work/annotate.err" | grep -v '/0018-'; then exit 1; fi
pages=0
for yaml in "$work"/yaml/*.yaml; do
  id=$(sed -n 's/^  id: *"\{0,1\}\([^"]*\)"\{0,1\}$/\1/p' "$yaml" | head -1)
  page="$work/pages/$id.html"
  [ -s "$page" ] || { echo "no page for $yaml"; exit 1; }
  if [ "$(basename "$yaml")" = 0018-barbecue-style_country_ribs.yaml ]; then
    grep -q "must be a list of at least one object" "$page" || { echo "0018's page does not list its error"; exit 1; }
    pages=$((pages + 1))
    continue
  fi
  units=$(grep -c '^- motion:' "$yaml")
  drawn=$(grep -o '<g id="u[0-9]*" class="node"' "$page" | wc -l)
  [ "$units" -eq "$drawn" ] || { echo "$id: $drawn motion nodes drawn for $units units"; exit 1; }
  pages=$((pages + 1))
done
echo "$pages pages of the lab's subgraphs, each unit drawn"
