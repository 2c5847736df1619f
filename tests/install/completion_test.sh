#!/usr/bin/env bash
# The bash completion scripts the tools write (--bash-completion, installed with them)
# complete options, the values of options with a fixed set (methods, formats), and files.
#   completion_test.sh COMPLETIONS_DIR
set -euo pipefail
folder=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
touch video.yaml universal.txt
failed=0
# complete TOOL WORD...: what TAB offers after the words (the last one being completed).
complete_words() {
  local tool=$1
  shift
  COMP_WORDS=("$tool" "$@")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMPREPLY=()
  "_${tool//-/_}"
  printf '%s\n' "${COMPREPLY[@]}" | sort | tr '\n' ' ' | sed 's/ $//'
}
expect() {  # EXPECTED TOOL WORD...
  local expected=$1
  shift
  local actual
  actual=$(complete_words "$@")
  if [ "$actual" != "$expected" ]; then
    echo "completing '$*': expected '$expected', got '$actual'" >&2
    failed=1
  fi
}
for tool in foon-annotate foon-merge foon-retrieve; do
  # shellcheck disable=SC1090
  source "$folder/$tool"
  complete -p "$tool" | grep -q -- "-F _${tool//-/_} $tool" || { echo "$tool: no complete -F" >&2; failed=1; }
done
expect "--method" foon-retrieve --meth
expect "bfs fewest-inputs h1 h2 ids knuth list optimal success-rate" foon-retrieve --method ""
expect "fewest-inputs" foon-retrieve --method f
expect "clips dot html json pddl plan text" foon-retrieve --format ""
expect "dot html idless json lab" foon-annotate -f ""
expect "json json-lab" foon-merge --format j
expect "json json-lab" foon-merge --format = j
expect "json" foon-merge --stats = j
expect "--spreadsheet-safe --stats --strict --suggest-labels" foon-merge --s
expect "universal.txt" foon-retrieve --foon u
expect "video.yaml" foon-annotate v
expect "" foon-retrieve --goal t
exit $failed
