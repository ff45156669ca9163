# Shared by the tool shell tests: `source common.sh TOOL_NAME`, then `run`, `fail`, `finish`.
# Every failing run must exit with the expected code, print the one-line error shape
# ("TOOL: error: ..."), and leave neither its output nor a temporary beside it.
tool_name=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# run CODE DESCRIPTION OUTPUT -- command...   (OUTPUT: the file a failure must not leave, or -)
run() {
  local want=$1 what=$2 out=$3
  shift 4
  "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    fail "$what: exit $got, expected $want"
    cat "$tmp/stderr"
  else
    echo "ok: $what (exit $got)"
  fi
  if [ "$want" -ne 0 ]; then
    grep -q "^$tool_name: error: " "$tmp/stderr" || fail "$what: no one-line error"
  fi
  if [ "$want" -ne 0 ] && [ "$out" != "-" ]; then
    [ -e "$out" ] && fail "$what: left an output file"
    ls "$out".tmp* >/dev/null 2>&1 && fail "$what: left a temporary file"
  fi
  return 0
}

finish() {
  echo "$failures failure(s)"
  [ "$failures" -eq 0 ]
}
