#!/usr/bin/env bash
# The output README.md shows for `make` is what `make` prints: the pipeline is run on the
# shipped videos into a scratch build folder with the built tools, and the README's block
# (the one after "It prints the merge's statistics") must appear in its output, line for line.
#   readme_example.sh FOON_ANNOTATE FOON_MERGE FOON_RETRIEVE
# (FOON_CORPUS=DIR runs it on another corpus than videos_annotations/: tests/corpus/new_video.sh.)
set -u
annotate=$1 merge=$2 retrieve=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

awk '/It prints the merge.s statistics/ {found = 1} found && /^```$/ {inside = !inside; if (!inside) exit; next}
     inside {print}' "$root/README.md" >"$work/readme.txt"
[ "$(wc -l <"$work/readme.txt")" -ge 10 ] || { echo "no example output found in README.md"; exit 1; }

# The README's `make` is the default goal, all: the tools built, then this pipeline.
goal=$(make -C "$root" -pq BUILD="$work/build" 2>/dev/null | sed -n 's/^\.DEFAULT_GOAL := //p')
[ "$goal" = all ] || { echo "make's default goal is '$goal', not all (the tools built, then the pipeline)"; exit 1; }

corpus=${FOON_CORPUS:-$root/videos_annotations}
make -s -C "$root" BUILD="$work/build" ANNOTATE="$annotate" MERGE="$merge" RETRIEVE="$retrieve" \
  $([ -n "${FOON_CORPUS:-}" ] && echo CORPUS="$corpus" LABELS="$corpus/labels.yaml") pipeline \
  >"$work/make.txt" 2>&1 || { cat "$work/make.txt"; exit 1; }
sed 's/ *$//' "$work/make.txt" >"$work/printed.txt"

# The README's lines, in order, in what make printed, their numbers and column widths
# aside: a video or a goal added to the corpus changes the counts and adds a row, and the
# README still shows what make prints.
shape() { sed -E 's/[0-9]+/N/g; s/ +/ /g; s/ $//' "$1"; }
shape "$work/readme.txt" >"$work/readme.shape"
shape "$work/printed.txt" >"$work/printed.shape"
missing=$(awk 'NR == FNR {want[++n] = $0; next} i < n && $0 == want[i + 1] {i++} END {if (i < n) print want[i + 1]}' \
  "$work/readme.shape" "$work/printed.shape")
if [ -n "$missing" ]; then
  echo "README.md's example output is not what make prints: from this line on, make did not print it in order:"
  echo "$missing"
  cat "$work/make.txt"
  exit 1
fi
# The numbers too, while the corpus is the one the README counts.
videos=$(ls "$corpus"/*.yaml | grep -vc '/labels.yaml$')
if grep -qx "subgraphs merged: *$videos" "$work/readme.txt"; then
  missing=$(awk 'NR == FNR {want[++n] = $0; next} i < n && $0 == want[i + 1] {i++} END {if (i < n) print want[i + 1]}' \
    "$work/readme.txt" "$work/printed.txt")
  if [ -n "$missing" ]; then
    echo "README.md's example output differs from what make prints, from this line on: $missing"
    exit 1
  fi
fi
# The README's Python lines run as written, from the repository's root, where `import foon`
# finds the module make built (foon/__init__.py hands the import on to it): here a copy of
# the root with make's build folder, the module that of FOON_PYTHON_DIR when given.
if [ -z "${FOON_CORPUS:-}" ] && [ -n "${FOON_PYTHON_DIR:-}" ]; then
  mkdir "$work/root" && cp -r "$root/foon" "$root/videos_annotations" "$work/root/" && ln -s "$work/build" "$work/root/build"
  awk '/^```python$/ {inside = 1; next} inside && /^```$/ {exit} inside {print}' "$root/README.md" >"$work/root/readme.py"
  mkdir -p "$work/build/python" && ln -sf "$FOON_PYTHON_DIR"/foon*.so "$work/build/python/"
  (cd "$work/root" && env -u PYTHONPATH python3 readme.py) >"$work/python.txt" 2>&1 ||
    { echo "README.md's Python lines failed:"; cat "$work/python.txt"; exit 1; }
  head -1 "$work/python.txt" | grep -q '^executable, ' ||
    { echo "README.md's Python lines printed no executable tree:"; cat "$work/python.txt"; exit 1; }
  # Without a built module, `import foon` at the root says what to do.
  said=$(cd "$work/root" && rm "$work/build/python"/foon*.so && env -u PYTHONPATH python3 -c 'import foon' 2>&1 | tail -1)
  case $said in
    *"the Python module is not built: run \`make\`"*) ;;
    *) echo "import foon without a built module said: $said"; exit 1 ;;
  esac
fi
echo "README.md's example output is what make prints ($(wc -l <"$work/readme.txt") lines)"
