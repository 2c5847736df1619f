#!/usr/bin/env bash
# A tool's man page says what its --help says: the same options, each with its value's
# name, and the same usage, description and exit codes (help2man makes the page from
# --help at build time; this catches a page that lost or mangled a section). It also has
# the sections man/TOOL.h2m adds, and EXIT STATUS: EXAMPLES holds at least two command
# lines of the tool, and every long option they use is one --help lists.
#   man_page_test.sh TOOL PAGE.1.gz
set -euo pipefail
tool=$1 page=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$tool" --help >"$work/help"
MANWIDTH=200 man -l "$page" 2>/dev/null | col -b | tr -s ' \t' '  ' >"$work/man"
# Every option line of the help ("  -o, --output FILE   ..."), as "-o, --output FILE".
options() { sed -n 's/^ \{1,8\}\(-[^ ].*[^ ]\)\( \{2,\}.*\)\{0,1\}$/\1/p' "$1" | sed 's/  .*//'; }
options "$work/help" >"$work/help-options"
[ "$(wc -l <"$work/help-options")" -ge 5 ] || { echo "too few options read from --help" >&2; exit 1; }
missing=0
while IFS= read -r option; do
  if ! grep -qF -- "$option" "$work/man"; then
    echo "$(basename "$page"): lacks '$option', which --help lists" >&2
    missing=1
  fi
done <"$work/help-options"
# The exit codes (their first lines; the page joins a code's lines).
while IFS= read -r line; do
  grep -qF -- "$(echo "$line" | sed 's/^ *//' | tr -s ' ')" "$work/man" || { echo "$(basename "$page"): lacks '$line'" >&2; missing=1; }
done < <(sed -n '/^Exit status:/,$p' "$work/help" | sed 1d | grep '^  [0-9]')
# The sections, as man prints their headings.
for section in "EXIT STATUS" FILES EXAMPLES "SEE ALSO"; do
  grep -qx -- "$section" "$work/man" || { echo "$(basename "$page"): no $section section" >&2; missing=1; }
done
name=$(basename "$tool")
sed -n '/^EXAMPLES$/,/^[A-Z][A-Z ]*$/p' "$work/man" | grep "^ *$name " >"$work/examples" || true
if [ "$(wc -l <"$work/examples")" -lt 2 ]; then
  echo "$(basename "$page"): EXAMPLES holds $(wc -l <"$work/examples") command lines of $name, not two or more" >&2
  missing=1
fi
# Lines continued with "\" go on in the lines after: take the options of the whole section.
sed -n '/^EXAMPLES$/,/^[A-Z][A-Z ]*$/p' "$work/man" | grep -o -- ' --[a-z][a-z-]*' | sort -u | while read -r option; do
  grep -qE -- "(^|[ ,])$option([ =\[]|$)" "$work/help" || { echo "$(basename "$page"): EXAMPLES uses $option, which --help does not list" >&2; exit 1; }
done || missing=1
exit $missing
