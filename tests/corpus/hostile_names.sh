#!/usr/bin/env bash
# A file name is data: an annotation named `id>PWNED`.yaml or $(shell touch PWNED).yaml
# runs nothing, and neither does a subgraph so named in SUBGRAPH_DIR; such a name, or one
# with a space, a quote or a newline, is refused before anything runs, with the message
# docs/annotating.md states, the name shown as it is (a control character as '?'). A
# LABELS value with a space is refused the same way, and so is a FIFO named *.yaml. Names
# of letters, digits, '.', '_' and '-' still go through. Each case is make reading its rules and stopping, so the test
# takes a second.
#   hostile_names.sh FOON_ANNOTATE FOON_MERGE FOON_RETRIEVE
set -u
annotate=$(realpath "$1") merge=$(realpath "$2") retrieve=$(realpath "$3")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
# make's shells run in $root (make -C); PWNED there would be left by an earlier run.
if [ -e "$root/PWNED" ]; then
  echo "$root/PWNED exists before the test: remove it, then run the test again"
  exit 1
fi
cp -r "$root/videos_annotations" "$work/corpus"
mkdir "$work/lab"
"$annotate" "$root/videos_annotations/crushed-ice.yaml" -o "$work/lab/crushed-ice.txt" || exit 1
cd "$work" || exit 1  # so that a relative PWNED would land in $work, which is searched too

# pipeline ARGS...: make's pipeline on the copied corpus into $work/build, its output in $work/make.txt
pipeline() {
  make -C "$root" BUILD="$work/build" CORPUS="$work/corpus" LABELS="$work/corpus/labels.yaml" \
    ANNOTATE="$annotate" MERGE="$merge" RETRIEVE="$retrieve" "$@" >"$work/make.txt" 2>&1
}

# refused WHAT EXPECTED_LINE: make exited 2, printed EXPECTED_LINE as its error, ran nothing
refused() {
  local what=$1 expected=$2 status=$3 bad=0 line
  line=$(grep -F '*** ' "$work/make.txt" | sed -E 's/^Makefile:[0-9]+: //')
  if [ "$status" != 2 ]; then
    echo "$what: make exited $status, not 2"
    bad=1
  elif [ "$line" != "*** $expected.  Stop." ]; then
    echo "$what: make did not say:"
    echo "  *** $expected.  Stop."
    bad=1
  else
    echo "$what: refused: $expected"
  fi
  if [ -n "$(find "$root" -maxdepth 1 -name PWNED)$(find "$work" -name PWNED)" ]; then
    echo "$what: a PWNED file was made: make ran what the name says"
    rm -f "$root/PWNED"
    bad=1
  fi
  if [ -e "$work/build" ]; then
    echo "$what: make wrote $work/build before refusing"
    bad=1
  fi
  [ $bad = 0 ] || { tail -5 "$work/make.txt"; failed=1; }
  rm -rf "$work/build"
}

names=('`id>PWNED`.yaml' '$(shell touch PWNED).yaml' 'my salad.yaml' "it's.yaml" 'say "cheese".yaml' $'two\nlines.yaml'
       'café.yaml' 'a;b.yaml')
for name in "${names[@]}"; do
  cp "$work/corpus/crushed-ice.yaml" "$work/corpus/$name"
  # A copy has crushed-ice's video id: were it used, the pipeline would fail for that too.
  pipeline pipeline
  status=$?
  shown=${name//$'\n'/?}
  refused "annotation $(printf %q "$name")" \
    "$work/corpus/$shown: a file name the pipeline cannot use safely; rename it with letters, digits, '.', '_' and '-' only" $status
  rm -f "$work/corpus/$name"
done

# A FIFO named like an annotation would block whatever opens it: make itself, as it reads
# its rules (foon-annotate --list-drafts reads the corpus then). It is refused as a name is,
# never opened.
mkfifo "$work/corpus/piped.yaml"
timeout 60 make -C "$root" BUILD="$work/build" CORPUS="$work/corpus" LABELS="$work/corpus/labels.yaml" \
  ANNOTATE="$annotate" MERGE="$merge" RETRIEVE="$retrieve" pipeline >"$work/make.txt" 2>&1
status=$?
refused "a FIFO piped.yaml" \
  "$work/corpus/piped.yaml: not a regular file (a FIFO, a device, a socket or a folder), which the pipeline does not read; remove it" $status
rm -f "$work/corpus/piped.yaml"

# A folder of subgraphs to merge (make universal SUBGRAPH_DIR=...) is read the same way.
for name in '`id>PWNED`.txt' '$(shell touch PWNED).txt'; do
  cp "$work/lab/crushed-ice.txt" "$work/lab/$name"
  make -C "$root" BUILD="$work/build" MERGE="$merge" LABELS= SUBGRAPH_DIR="$work/lab" universal >"$work/make.txt" 2>&1
  status=$?
  refused "subgraph $name" \
    "$work/lab/$name: a file name the pipeline cannot use safely; rename it with letters, digits, '.', '_' and '-' only" $status
  rm -f "$work/lab/$name"
done

# A labels file whose path has a space (or a quote) would be split or unquoted.
cp "$work/corpus/labels.yaml" "$work/corpus/my labels.yaml"
make -C "$root" BUILD="$work/build" CORPUS="$work/corpus" LABELS="$work/corpus/my labels.yaml" \
  ANNOTATE="$annotate" MERGE="$merge" RETRIEVE="$retrieve" pipeline >"$work/make.txt" 2>&1
status=$?
refused "LABELS with a space" \
  "LABELS=$work/corpus/my labels.yaml: a path the pipeline cannot use safely; use letters, digits, '.', '_', '-' and '/' only, not starting with '-'" $status
rm -f "$work/corpus/my labels.yaml"

# Names of the allowed characters go through: the subgraph of one is made.
cp "$work/corpus/crushed-ice.yaml" "$work/corpus/Crushed_ice.v2-copy.yaml"
if pipeline "$work/build/subgraphs/Crushed_ice.v2-copy.txt" && [ -s "$work/build/subgraphs/Crushed_ice.v2-copy.txt" ]; then
  echo "Crushed_ice.v2-copy.yaml: accepted, its subgraph made"
else
  echo "Crushed_ice.v2-copy.yaml: a name of letters, digits, '.', '_' and '-' was not annotated"
  cat "$work/make.txt"
  failed=1
fi
# Make's settings come from its command line only: a BUILD or PORT that the environment
# exports chooses nothing (`make clean` would have removed the folder BUILD named).
said=$(BUILD="$work/victim" PORT=3000 make -s -n -C "$root" clean serve 2>&1)
case $said in
  *"$work/victim"* | *"--port"*) echo "make took BUILD or PORT from the environment: $said"; failed=1 ;;
  *"rm -rf -- 'build'"*) echo "BUILD and PORT in the environment: not taken" ;;
  *) echo "make -n clean serve said: $said"; failed=1 ;;
esac
exit $failed
