#!/usr/bin/env bash
# foon-retrieve against a plain Python implementation of the course's search
# (bench/course_search.py), on the course's data: FOON.txt, its kitchen, its 5 goals, bfs,
# the trees written to a folder. Both are first checked to write the course's reference
# output byte for byte; then the two whole commands run alternately RUNS times each, and
# the median of each and their ratio are printed.
#   bench/course_ratio.sh BUILD_DIR [DATA_DIR] [RUNS]
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
root=$(cd "$(dirname "$0")/.." && pwd)
data=${2:-$root/../shared/data}/foon-assignment
runs=${3:-21}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

ours=("$build/retriever/foon-retrieve" -q --foon "$data/FOON.txt" --kitchen "$data/kitchen.json"
      --goals "$data/goal_nodes.json" --utensils "$data/utensils.txt" --method bfs -o "$work/ours")
python=(python3 "$root/bench/course_search.py" "$data/FOON.txt" "$data/kitchen.json" "$data/goal_nodes.json"
        "$data/utensils.txt" "$work/python")
"${ours[@]}" 2>/dev/null || true  # whipped cream's tree leans on a loop: exit 1, as documented
"${python[@]}"
diff -r "$work/ours" "$data/expected-bfs" >/dev/null || { echo "foon-retrieve differs from the reference"; exit 1; }
diff -r "$work/python" "$data/expected-bfs" >/dev/null || { echo "course_search.py differs from the reference"; exit 1; }

seconds() {  # seconds COMMAND...: the wall time of one run
  local start end
  start=$(date +%s%N)
  "$@" >/dev/null 2>&1 || true
  end=$(date +%s%N)
  echo "scale=6; ($end - $start) / 1000000000" | bc
}
: >"$work/ours.times"
: >"$work/python.times"
for ((i = 0; i < runs; i++)); do
  seconds "${ours[@]}" >>"$work/ours.times"
  seconds "${python[@]}" >>"$work/python.times"
done
median() { sort -n "$1" | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
ours_median=$(median "$work/ours.times")
python_median=$(median "$work/python.times")
printf 'foon-retrieve: %.1f ms, course_search.py: %.1f ms (medians of %d alternating runs); %.1f times faster\n' \
  "$(echo "$ours_median * 1000" | bc)" "$(echo "$python_median * 1000" | bc)" "$runs" \
  "$(echo "scale=2; $python_median / $ours_median" | bc)"
