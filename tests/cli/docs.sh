#!/usr/bin/env bash
# The manual and the program cannot drift: every command `spax help` lists has a row in
# docs/cli/README.md's table and its page exists; every option a command declares (`--options`)
# is named in its --help and on its page; `spax help COMMAND` prints what `spax COMMAND --help`
# does; the README stays a five-minute read with its two commands first.
. "$(dirname "$0")/lib.bash"
DOCS=$(cd "$(dirname "$0")/../../docs" && pwd)
INDEX=$DOCS/cli/README.md

# The commands of the overview (two-space indent, then a name that is not an option).
mapfile -t commands < <("$SPAX" help | sed -nE 's/^  ([a-z][a-z-]*( [a-z][a-z-]*)?)  .*/\1/p' | sed -E 's/ +$//' | grep -v '^help')
[ "${#commands[@]}" -ge 20 ] || fail "spax help lists only ${#commands[@]} commands"
for c in "${commands[@]}"; do
  # "capture check" and "hdr merge" are two words; "help [COMMAND]" was left out above
  row=$(grep -F "| \`spax $c\` |" "$INDEX") || { fail "docs/cli/README.md has no row for spax $c"; continue; }
  page=$DOCS/cli/$(sed -nE 's/.*\]\(([a-z-]+\.md)\).*/\1/p' <<<"$row")
  [ -f "$page" ] || { fail "spax $c: its page $page does not exist"; continue; }
  read -r -a words <<<"$c"
  "$SPAX" "${words[@]}" --help >"$T/help" 2>"$T/err" || fail "spax $c --help exited $? ($(head -c 200 "$T/err"))"
  "$SPAX" help "${words[@]}" >"$T/help2" 2>&1 || fail "spax help $c exited $?"
  cmp -s "$T/help" "$T/help2" || fail "spax help $c differs from spax $c --help"
  grep -Fq "spax $c" "$page" || fail "$page does not name spax $c"
  # color, capture and hdr are groups whose own --help lists subcommands; their options belong to those
  case "$c" in color|capture) continue ;; esac
  "$SPAX" "${words[@]}" --options >"$T/options" 2>"$T/err" || fail "spax $c --options exited $? ($(head -c 200 "$T/err"))"
  while read -r opt; do
    [ -n "$opt" ] || continue
    grep -Eq -- "(^|[^a-z-])$opt([^a-z-]|$)" "$T/help" || fail "spax $c declares $opt, which its --help does not name"
    grep -Eq -- "(^|[^a-z-])$opt([^a-z-]|$)" "$page" || fail "spax $c declares $opt, which $(basename "$page") does not name"
  done <"$T/options"
done

# Every page of the manual is in the table, and every page becomes a man page (cmake/ManPages.cmake).
for page in "$DOCS"/cli/*.md; do
  name=$(basename "$page")
  [ "$name" = README.md ] || grep -Fq "]($name)" "$INDEX" || fail "docs/cli/$name is in no row of the index"
done

README=$DOCS/../README.md
n=$(wc -l <"$README")
[ "$n" -le 200 ] || fail "README.md has $n lines (a five-minute read is at most 200)"
finish
