#!/usr/bin/env bash
# An output that is not a regular file is written into, never replaced: a character device
# (made with mknod, which needs root: that part is skipped, with a message, otherwise), a
# FIFO with a reader, /proc/self/fd/N, "-"; a symbolic link stays a link and the file it
# names is replaced; a folder is refused. Each tool's outputs are checked.
#   special_outputs.sh FOON_ANNOTATE FOON_MERGE FOON_RETRIEVE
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
# expect_status WHAT WANTED COMMAND...: runs COMMAND, its standard error into stderr.
expect_status() {
  local what=$1 wanted=$2
  shift 2
  timeout 120 "$@" 2>stderr  # a tool that waited for ever on a FIFO would hang the test
  local status=$?
  [ "$status" = "$wanted" ] || { fail "$what: exit $status, not $wanted"; cat stderr; }
}

tea=$root/examples/tea
video=$root/videos_annotations/greek-salad.yaml
lists=(--kitchen "$tea/kitchen.json" --goals "$tea/goals.json" --method bfs)
"$merge" -q "$tea/foon.txt" -o merged.txt
"$annotate" "$video" -o subgraph.txt
"$retrieve" -q --foon "$tea/foon.txt" "${lists[@]}" -o trees
tree=output_BFS_tea.txt

# A character device, like /dev/null: every output of every tool onto it.
if mknod null c 1 3 2>/dev/null && echo probe >null 2>/dev/null; then
  still_null() { [ -c null ] && [ "$(stat -c %t:%T null)" = 1:3 ] || fail "$1 replaced the character device"; }
  for option in -o --write-vocabulary-schema --suggest-labels; do
    expect_status "foon-merge $option device" 0 "$merge" -q "$tea/foon.txt" "$option" null
    still_null "foon-merge $option"
  done
  mkdir index && mknod index/FOON-object_index.txt c 1 3
  expect_status "foon-merge --write-index with a device" 0 "$merge" -q "$tea/foon.txt" -o /dev/null --write-index index
  [ -c index/FOON-object_index.txt ] || fail "foon-merge --write-index replaced the character device"
  [ -f index/FOON-state_index.txt ] || fail "foon-merge --write-index did not write the other files"
  expect_status "foon-annotate -o device" 0 "$annotate" "$video" -o null
  still_null "foon-annotate -o"
  expect_status "foon-annotate --import -o device" 0 "$annotate" --import subgraph.txt -o null
  still_null "foon-annotate --import -o"
  mkdir device-trees && mknod "device-trees/$tree" c 1 3
  expect_status "foon-retrieve -o with a device" 0 "$retrieve" -q --foon "$tea/foon.txt" "${lists[@]}" -o device-trees
  [ -c "device-trees/$tree" ] || fail "foon-retrieve replaced the character device"
else
  echo "skipped the character device: mknod needs root, and a file system that allows devices"
fi

# A FIFO, read by cat: what is written through it is the output, and it stays a FIFO.
through_fifo() {  # through_fifo NAME FIFO COMPLETE COMMAND...
  local name=$1 fifo=$2 complete=$3
  shift 3
  timeout 120 cat "$fifo" >from-fifo &  # bounded: a FIFO replaced by a file is never written
  local reader=$!
  expect_status "$name" 0 "$@"
  # Opened for reading and writing (which never waits) and closed: a reader still waiting
  # for a writer, because the tool never opened the FIFO, sees the end of it.
  exec 9<>"$fifo"
  exec 9>&-
  wait "$reader"
  [ -p "$fifo" ] || fail "$name replaced the FIFO"
  cmp -s from-fifo "$complete" || fail "$name: what came through the FIFO is not the output"
}
mkfifo fifo
through_fifo "foon-merge -o FIFO" fifo merged.txt "$merge" -q "$tea/foon.txt" -o fifo
through_fifo "foon-annotate -o FIFO" fifo subgraph.txt "$annotate" "$video" -o fifo
mkdir fifo-trees && mkfifo "fifo-trees/$tree"
through_fifo "foon-retrieve -o with a FIFO" "fifo-trees/$tree" "trees/$tree" \
  "$retrieve" -q --foon "$tea/foon.txt" "${lists[@]}" -o fifo-trees

# /proc/self/fd/N, /dev/fd/N, /dev/stdout: the tool's own descriptor, written into as the
# shell set it up: a pipe, or a file opened to append to (a log keeps what it held).
"$merge" -q "$tea/foon.txt" -o /proc/self/fd/1 2>stderr | cat >piped.txt
cmp -s piped.txt merged.txt || fail "foon-merge -o /proc/self/fd/1 (a pipe): not the output"
printf 'old\n' >fd3.txt
expect_status "foon-merge -o /proc/self/fd/3" 0 "$merge" -q "$tea/foon.txt" -o /proc/self/fd/3 3>>fd3.txt
{ printf 'old\n'; cat merged.txt; } >appended.txt
cmp -s fd3.txt appended.txt || fail "foon-merge -o /proc/self/fd/3 (a file opened to append): not appended to"
printf 'old\n' >log.txt
"$merge" -q "$tea/foon.txt" -o /dev/stdout >>log.txt || fail "foon-merge -o /dev/stdout >>log.txt failed"
cmp -s log.txt appended.txt || fail "foon-merge -o /dev/stdout >>log.txt: the log lost what it held"
[ -f log.txt ] && [ ! -L log.txt ] || fail "foon-merge -o /dev/stdout: the log is no longer a plain file"

# An output replaced keeps its permissions; a new one gets the umask's.
printf 'old\n' >private.txt
chmod 600 private.txt
expect_status "foon-merge -o a 0600 file" 0 "$merge" -q "$tea/foon.txt" -o private.txt
[ "$(stat -c %a private.txt)" = 600 ] || fail "foon-merge -o: a 0600 file became $(stat -c %a private.txt)"
(umask 077 && "$merge" -q "$tea/foon.txt" -o new-private.txt) || fail "foon-merge -o under umask 077 failed"
[ "$(stat -c %a new-private.txt)" = 600 ] || fail "foon-merge -o under umask 077 made $(stat -c %a new-private.txt)"

# A FIFO whose reader leaves early: a write error (exit 4), no signal, no temporary left.
for i in $(seq 1 10000); do printf 'O\tbowl %s\t0\nM\tstir\t<Assumed>\nO\tbowl %s\t0\nS\tstirred\n//\n' "$i" "$i"; done >large.txt
mkfifo early
(head -c 10 early >/dev/null &)
expect_status "foon-merge -o a FIFO whose reader leaves" 4 "$merge" -q large.txt -o early-out.txt -o early
[ ! -e early-out.txt ] || fail "foon-merge: an output was replaced although another could not be written"
ls ./*.tmp.* >/dev/null 2>&1 && fail "a temporary file was left behind: $(ls ./*.tmp.*)"

# A symbolic link stays, its file is replaced; a dangling one makes its file.
printf 'old\n' >target.txt
ln -s target.txt link.txt
ln -s made.txt dangling.txt
expect_status "foon-merge -o link" 0 "$merge" -q "$tea/foon.txt" -o link.txt -o dangling.txt
[ -L link.txt ] && [ "$(readlink link.txt)" = target.txt ] || fail "foon-merge -o link: the link is gone"
cmp -s target.txt merged.txt || fail "foon-merge -o link: the file it names is not the output"
[ -L dangling.txt ] && cmp -s made.txt merged.txt || fail "foon-merge -o dangling link: not made through it"
ls ./*.tmp.* >/dev/null 2>&1 && fail "a temporary file was left behind: $(ls ./*.tmp.*)"

# "-" is standard output, for every tool; no file named "-" is made.
"$merge" -q "$tea/foon.txt" -o - >dash.txt && cmp -s dash.txt merged.txt || fail "foon-merge -o -: not standard output"
"$annotate" "$video" -o - >dash.txt && cmp -s dash.txt subgraph.txt || fail "foon-annotate -o -: not standard output"
"$retrieve" -q --foon "$tea/foon.txt" "${lists[@]}" -o - >dash.txt
grep -q '^# bfs: tea' dash.txt || fail "foon-retrieve -o -: not standard output"
[ -e ./- ] && fail "a file named '-' was made"

# A folder is no output.
mkdir folder
expect_status "foon-merge -o folder" 4 "$merge" -q "$tea/foon.txt" -o folder
[ "$(cat stderr)" = "foon-merge: error: cannot write folder: it is a folder" ] || fail "foon-merge -o folder said: $(cat stderr)"

[ $failed = 0 ] && echo "devices, FIFOs, /proc/self/fd, links and '-' written into, none replaced"
exit $failed
