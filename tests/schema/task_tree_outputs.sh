#!/usr/bin/env bash
# foon-retrieve's JSON output, for every method and for a tree that is not executable,
# validates against schemas/task_tree.schema.json.  Usage: task_tree_outputs.sh FOON-RETRIEVE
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
/usr/bin/python3 "$here/validate.py" "$here/../../schemas/task_tree.schema.json" "$work"/all/*.json "$work"/incomplete/*.json
