#!/usr/bin/env bash
# A pack read from standard input (or a FIFO), which can be read only once, gives the trees
# the same pack gives by its path: the course's FOON, whose pack holds its index in the
# course's model, and the same FOON with the lab's times, whose own model is level 3.
#   pack_on_standard_input.sh FOON_MERGE FOON_RETRIEVE EXAMPLES_DIR
set -u
merge=$(realpath "$1") retrieve=$(realpath "$2") tea=$(realpath "$3")/tea
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
cd "$work" || exit 1
# The course's text has no motion flag and no time.
sed -e 's/^\(O\t[^\t]*\)\t.*$/\1/' -e 's/^\(M\t[^\t]*\)\t.*$/\1/' "$tea/foon.txt" >course.txt
for foon in course.txt "$tea/foon.txt"; do
  for index in assignment level3; do
    name="$(basename "$foon" .txt) indexed in $index"
    "$merge" -q "$foon" --pack-index "$index" -o tea.foonpack || { echo "$name: merge failed"; exit 1; }
    by_path=$("$retrieve" -q --foon tea.foonpack --kitchen "$tea/kitchen.json" --goals "$tea/goals.json" \
      --method optimal --format plan 2>&1; echo "exit $?")
    on_stdin=$("$retrieve" -q --foon - --kitchen "$tea/kitchen.json" --goals "$tea/goals.json" \
      --method optimal --format plan <tea.foonpack 2>&1; echo "exit $?")
    if [ "$by_path" = "$on_stdin" ] && [[ "$by_path" == *"exit 0" ]]; then
      echo "$name: the same trees on standard input"
    else
      printf '%s: by path:\n%s\non standard input:\n%s\n' "$name" "$by_path" "$on_stdin"
      failed=1
    fi
  done
done
exit "$failed"
