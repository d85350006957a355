# Shared by the CLI test scripts: `check NAME COMMAND...` and
# `expect_error NAME TEXT ARGS...` (flexnav ARGS must fail with one stderr line containing TEXT).
# Needs $flexnav; makes the scratch folder $work (removed on exit unless FLEXNAV_KEEP_WORK is set,
# for reading what a failed check saw); counts into $failures.
work=$(mktemp -d)
if [ -n "${FLEXNAV_KEEP_WORK:-}" ]; then echo "scratch folder kept: $work"; else trap 'rm -rf "$work"' EXIT; fi
failures=0
py=/usr/bin/python3  # the Debian python, whatever else is first on PATH
check() {
  local name="$1"; shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; failures=$((failures + 1)); fi
}
expect_error() {
  local name="$1" text="$2"; shift 2
  "$flexnav" "$@" > "$work/out.txt" 2> "$work/err.txt"
  local rc=$? lines
  lines=$(wc -l < "$work/err.txt")
  if [ $rc -ne 0 ] && [ "$lines" -eq 1 ] && grep -q -- "$text" "$work/err.txt"; then
    echo "ok   $name: $(cat "$work/err.txt")"
  else
    echo "FAIL $name (rc=$rc, $lines stderr lines):"; cat "$work/err.txt"; failures=$((failures + 1))
  fi
}
json_ok() {  # json_ok FILE PYTHON_EXPRESSION_ON_j
  $py -c "import json,sys; j=json.load(open('$1')); sys.exit(0 if ($2) else 1)"
}
finish() {  # finish WHAT
  [ $failures -eq 0 ] && echo "all $1 checks passed" || echo "$failures $1 check(s) failed"
  exit $((failures > 0))
}
