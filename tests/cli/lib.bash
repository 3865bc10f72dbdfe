# Sourced by the CLI tests: $SPAX is the binary under test, $T a fresh folder removed at exit.
set -u
SPAX=$1
# Debian's own Python: scripts/setup installs numpy and OpenImageIO for it (a python3 earlier in
# PATH, e.g. pyenv's, may lack them).
PY=/usr/bin/python3
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# expect_error CODE PATTERN -- command...: exit code CODE and stderr matching PATTERN (grep -E).
expect_error() {
  local code=$1 pattern=$2; shift 3
  "$@" >"$T/out" 2>"$T/err"; local rc=$?
  [ "$rc" = "$code" ] || fail "$* exited $rc, expected $code ($(head -c 300 "$T/err"))"
  grep -Eq -- "$pattern" "$T/err" || fail "$*: message '$(head -c 300 "$T/err")' does not match '$pattern'"
}
json_check() {  # json_check FILE PYTHON-EXPRESSION-USING-j
  "$PY" -c "import json,sys; j=json.load(open(sys.argv[1])); assert $2, sys.argv[2]" "$1" "$2" || fail "json check: $2"
}
finish() { [ "$failures" = 0 ] && echo "ok" || { echo "$failures failure(s)"; exit 1; }; }
