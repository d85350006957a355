#!/usr/bin/env bash
# SIGTERM and SIGINT mid-run, as a user's Ctrl-C or a job scheduler's kill sends them: every long
# command stops within 1 s (2 s allowed here for a loaded machine: a functional bound, not a
# benchmark), exits 128 + the signal with one stderr line, and leaves no NAME.tmp.PID and no X
# server of its own; record and serve-igtl end normally on them. Then one writer per recording
# (a second `record` on one --out refuses at once) and a full disk at `record --replace`.
set -uo pipefail
flexnav="$1"
resources="$2"
source "$(dirname "$0")/check_lib.sh"
rec="$resources/recordings/virtual_colonoscope_1.5s.fnrec"
colon="$resources/anatomy/EdinGCA_3D_00090/large_intestine_20k.stl"

no_temporaries() { test -z "$(find "$work" -name '*.tmp.*' -o -name '.flexnav-write-test.*')"; }
# stop NAME SIGNAL EXPECTED_RC READY ARGS...: flexnav ARGS in the background without a display;
# once the shell condition READY holds (the run is under way), SIGNAL; then the checks.
set -m  # job control: background runs get the SIGINT a terminal's Ctrl-C sends (else it is ignored)
xvfb=""  # the last stopped run's own X server, if it started one
stop() {
  local name="$1" signal="$2" expected="$3" ready="$4"; shift 4
  env -u DISPLAY "$flexnav" "$@" > "$work/$name.out" 2> "$work/$name.err" &
  local pid=$!
  for _ in $(seq 1200); do eval "$ready" && break; kill -0 "$pid" 2> /dev/null || break; sleep 0.05; done
  check "$name: under way before the $signal" eval "$ready"
  xvfb=$(pgrep -P "$pid" -x Xvfb)
  local sent=$EPOCHREALTIME
  kill -s "$signal" "$pid"
  wait "$pid"
  local rc=$? took
  took=$($py -c "print(round($EPOCHREALTIME - $sent, 2))")
  check "$name: stopped within 2 s of the $signal (took $took s)" $py -c "import sys; sys.exit($took > 2.0)"
  check "$name: exit $expected (got $rc)" test "$rc" -eq "$expected"
  if [ "$expected" -ne 0 ]; then
    check "$name: one line on stderr, the signal named" \
      test "$(wc -l < "$work/$name.err")" -eq 1 -a "$(cat "$work/$name.err")" = "flexnav: error: stopped by $signal"
  fi
  check "$name: no temporary file left" no_temporaries
  if [ -n "$xvfb" ]; then
    check "$name: its X server ($xvfb) ended with it" bash -c "! kill -0 $xvfb 2>/dev/null"
  fi
}

"$flexnav" simulate --seconds 30 --seed 2 --noise none --out "$work/ins" > /dev/null  # rests in the cradle, uncalibrated
check "set-up simulation" test -s "$work/ins/imu.csv"

stop "simulate" SIGTERM 143 "sleep 1" simulate --seconds 600 --out "$work/long"
check "simulate: no output written" test ! -e "$work/long/imu.csv"

# shape opens its outputs before the long part: their temporaries are there when the signal comes.
tmp_there='test -n "$(find "$work" -name "*.tmp.*")"'
shape_args=(shape --instrument "$work/ins/instrument.json" --imu "$work/ins/imu.csv" --base "$work/ins/base.csv" --every-ms 1)
stop "shape" SIGTERM 143 "$tmp_there" "${shape_args[@]}" --out "$work/shape.csv" --sensors-out "$work/sensors.csv"
check "shape: no output placed" test ! -e "$work/shape.csv" -a ! -e "$work/sensors.csv"
stop "shape (Ctrl-C)" SIGINT 130 "$tmp_there" "${shape_args[@]}" --out "$work/shape.csv"

# render under an X server of its own, writing a video: stopped once the first frame is out.
stop "render" SIGTERM 143 'test -e "$work/frames/frame_00001.png"' render --imu "$work/ins/imu.csv" \
  --instrument "$work/ins/instrument.json" --base "$work/ins/base.csv" --mesh "$colon" --size 320x240 --fps 20 \
  --out "$work/frames" --video "$work/render.ogv"
check "render: ran under an X server of its own" test -n "$xvfb"
check "render: no video placed" test ! -e "$work/render.ogv"
# demo, once its X server is up (stopped later, in its device run, the backstop ends it: 1.06 s).
stop "demo" SIGTERM 143 'pgrep -P "$pid" -x Xvfb > /dev/null' demo --seconds 60 --frames 2 --width 320 --height 240 \
  --out "$work/demo"
check "demo: ran under an X server of its own" test -n "$xvfb"

# record and serve-igtl end on a signal: the recording whole, the counts printed, exit 0.
stop "record" SIGINT 0 'test -s "$work/slow.rec"' record --device "replay:$rec?speed=0.1" --out "$work/slow.rec"
check "record: the recording opens" "$flexnav" info "$work/slow.rec" > /dev/null
check "record: its counts printed" json_ok "$work/record.out" "j['frames'] > 0"
check "record: its lock released and removed" test ! -e "$work/slow.rec.lock"
stop "serve-igtl" SIGTERM 0 'grep -q listening "$work/serve-igtl.err"' serve-igtl --recording "$rec" --speed 0.1 \
  --port 0 --bind 127.0.0.1
check "serve-igtl: its counts printed" json_ok "$work/serve-igtl.out" "j['frames'] > 0"

# Two record --replace on one --out: the second refuses at once, the first goes on.
"$flexnav" record --device "replay:$rec?speed=0" --out "$work/one.rec" > /dev/null 2>&1
"$flexnav" record --device "replay:$rec?speed=0.1" --out "$work/one.rec" --replace > "$work/first.out" 2> "$work/first.err" &
first=$!
for _ in $(seq 200); do [ -e "$work/one.rec.lock" ] && break; sleep 0.05; done
expect_error "a second record on one --out" "one.rec: another run is writing it (" \
  record --device "replay:$rec?speed=0" --out "$work/one.rec" --replace
kill -INT "$first"
wait "$first"
check "the first record ends well (exit 0)" test $? -eq 0
check "the first record's frames are there" json_ok "$work/first.out" "j['frames'] > 0"

# record --replace on a full disk: a file size limit of 0 fails the header's write as ENOSPC
# would (no tmpfs to fill without mounting one); the old recording stays, no empty temporary.
cp "$work/one.rec" "$work/full.rec"
# Its stderr goes through a pipe, which the limit does not cover.
(trap '' XFSZ; ulimit -f 0; exec "$flexnav" record --device "replay:$rec?speed=0" --out "$work/full.rec" --replace 2>&1 > /dev/null) \
  | cat > "$work/full.err"
check "full disk: record fails" test "${PIPESTATUS[0]}" -ne 0
check "full disk: one line" test "$(wc -l < "$work/full.err")" -eq 1
check "full disk: the old recording is whole" cmp -s "$work/one.rec" "$work/full.rec"
check "full disk: no temporary left" no_temporaries
check "full disk: no lock left" test ! -e "$work/full.rec.lock"

finish "stop"
