#!/usr/bin/env bash
# foon-retrieve's JSON output, for every method and for a tree that is not executable,
# validates against schemas/task_tree.schema.json, and the kitchens and goals it reads against
# schemas/kitchen.schema.json.  Usage: task_tree_outputs.sh FOON-RETRIEVE
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cases="$here/../golden/retrieve"
"$1" -q --foon "$cases/tea-json/foon.txt" --kitchen "$cases/tea-json/kitchen.json" \
  --goals "$cases/tea-json/goals.json" --format json -o "$work/all" || true
printf '[]\n' >"$work/empty.json"
"$1" -q --foon "$cases/tea-json/foon.txt" --kitchen "$work/empty.json" \
  --goals "$cases/tea-json/goals.json" --method bfs --format json -o "$work/incomplete" || true
# A FOON searched in the lab's level 3: its objects' relations besides the course's fields.
bread="$cases/lab-model-covers-the-bread"
"$1" -q --foon "$bread/foon.txt" --kitchen "$bread/kitchen.json" --goal bread --state baked --method bfs \
  --format json -o "$work/level3"
grep -q '"relations"' "$work"/level3/*.json
/usr/bin/python3 "$here/validate.py" "$here/../../schemas/task_tree.schema.json" "$work"/all/*.json \
  "$work"/incomplete/*.json "$work"/level3/*.json
# Every kitchen and goals file of the golden cases, and one with relations, is a kitchen.
printf '[{"label": "bread", "states": ["baked", {"covered": "aluminium foil"}, {"seasoned": ["salt"]}], "any": true}]\n' \
  >"$work/relations.json"
/usr/bin/python3 "$here/validate.py" "$here/../../schemas/kitchen.schema.json" "$cases"/*/kitchen.json \
  "$cases"/*/goals.json "$work/relations.json"
