#!/usr/bin/env bash
# OpenIGTLink as a user meets it, against peers made with the OpenIGTLink library only: a tracker's
# server sends a moving BaseToTracker while `record --base-igtl` records the virtual device; the
# recording holds the base and its PLUS export follows it; `serve-igtl` plays the recording (its
# base moving as recorded) to a client that gets every sensor, the base, the centreline, TDATA and
# the status; the simulated procedure streamed with its base from the simulated tracker; each
# shape's quality (exported, served); bad inputs.
set -uo pipefail
flexnav="$1" sender="$2" probe="$3" resources="$4"
source "$(dirname "$0")/check_lib.sh"
instrument="$resources/instruments/demo_colonoscope.json"

check "serve-igtl --help" "$flexnav" serve-igtl --help > /dev/null

# The tracker: BaseToTracker moving 20 mm/s along x.
"$sender" --speed 20 --seconds 8 > "$work/sender.out" &
sender_pid=$!
for _ in $(seq 100); do [ -s "$work/sender.out" ] && break; sleep 0.05; done
port=$(awk '/^port/ {print $2}' "$work/sender.out")
"$flexnav" simulate --stream pty --noise none --sensors 32 --rate 200 --seconds 3 > "$work/dev.out" 2> "$work/dev.err" &
for _ in $(seq 200); do [ -s "$work/dev.out" ] && break; sleep 0.05; done
"$flexnav" record --device "$(head -1 "$work/dev.out")" --out "$work/r.fnrec" --instrument "$instrument" \
  --base-igtl "127.0.0.1:$port:BaseToTracker" > "$work/record.json"
check "record: 600 frames and the base at about 200 Hz" json_ok "$work/record.json" "j['frames'] == 600 and j['base_poses'] > 450"
wait "$sender_pid"
"$flexnav" info "$work/r.fnrec" > "$work/info.json"
check "info: format version 2, the base's source and its poses" json_ok "$work/info.json" \
  "j['format_version'] == 2 and j['base_source'] == '127.0.0.1:$port:BaseToTracker' and j['base_poses'] > 450"

"$flexnav" replay "$work/r.fnrec" --export-mha "$work/r.seq.mha" --every-ms 500 > /dev/null
"$flexnav" import-mha "$work/r.seq.mha" --transform BaseToTracker --out "$work/base.csv" > /dev/null
check "replay: the exported base moves 20 mm/s along x, as the tracker sent it (within 1 mm)" $py -c "
import csv, sys
rows = list(csv.DictReader(open('$work/base.csv')))
moved = float(rows[-1]['x']) - float(rows[0]['x'])
took = float(rows[-1]['t']) - float(rows[0]['t'])
print('moved %.2f mm in %.2f s' % (moved, took))
sys.exit(0 if len(rows) >= 5 and abs(moved - 20 * took) < 1.0 else 1)"

# serve-igtl plays the recording; the client asks for TDATA.
echo '{"name": "ModelToTracker", "matrix": [[1,0,0,5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}' > "$work/model.json"
"$flexnav" serve-igtl --recording "$work/r.fnrec" --port 0 --max-rate-hz 50 --set "ModelToTracker=$work/model.json" > "$work/serve.json" 2> "$work/serve.err" &
serve_pid=$!
for _ in $(seq 100); do grep -q "listening on" "$work/serve.err" 2>/dev/null && break; sleep 0.05; done
serve_port=$(sed -n 's/.*listening on 127.0.0.1:\([0-9]*\).*/\1/p' "$work/serve.err" | head -1)
"$probe" "$serve_port" 2.5 > "$work/probe.json"
wait "$serve_pid"
check "serve-igtl: exits 0 at the recording's end" test $? -eq 0
check "probe: 32 sensors, the base, the centreline (161 points), TDATA and an OK status" json_ok "$work/probe.json" \
  "all('Sensor%02dToTracker' % i in j['names'] for i in range(32)) and 'BaseToTracker' in j['names'] and
   j['centreline_points'] == 161 and j['counts'].get('TDATA', 0) > 20 and 'frames ' in j['status']"
check "probe: the --set transform too" json_ok "$work/probe.json" "'ModelToTracker' in j['names']"
check "probe: the recorded base moves as the tracker sent it (20 mm/s)" json_ok "$work/probe.json" \
  "print('base moved %.1f mm' % j['base_moved_mm']) or 30 < j['base_moved_mm'] < 55"
check "probe: at most 50 shapes a second (2.5 s)" json_ok "$work/probe.json" "20 < j['counts']['POLYDATA'] <= 130"
echo "serve-igtl: $(cat "$work/serve.json")"
check "serve-igtl: 600 frames, one client, no backlog (p99 under 50 ms; the 2 ms target is flexnav_bench_igtl's)" json_ok "$work/serve.json" \
  "j['frames'] == 600 and j['clients_accepted'] == 1 and j['latency_p99_us'] < 50000"
# The pipeline's latency apart from the rate limit's wait (--max-rate-hz 50), per client: present,
# finite, each part within the total; the progress lines and the last line per client tell them too.
check "serve-igtl: the client's pipeline, wait and send p50/p99, finite, within its total" json_ok "$work/serve.json" "
  [c := j['clients']] and len(c) == 1 and c[0]['states'] == j['states_sent'] and c[0]['peer'].startswith('127.0.0.1:') and
  all(type(c[0][k]) in (int, float) and 0 <= c[0][k] < 1e9 for k in c[0] if k.endswith('_us')) and
  all(c[0][p + '_p99_us'] <= c[0]['latency_p99_us'] and c[0][p + '_p50_us'] <= c[0][p + '_p99_us'] for p in ('pipeline', 'wait', 'send')) and
  j['pipeline_p50_us'] <= j['latency_p50_us'] and j['pipeline_p99_us'] <= j['latency_p99_us'] and j['pipeline_p50_us'] > 0 and
  c[0]['latency_p99_us'] == j['latency_p99_us']"
check "serve-igtl: progress lines tell each client's pipeline, wait and send" \
  grep -qE "^serve-igtl: [0-9]+ s, [0-9]+ frames, 1 clients, [0-9]+ states sent; 127\.0\.0\.1:[0-9]+ p50/p99 pipeline [0-9]+/[0-9]+ us, wait [0-9]+/[0-9]+ us, send [0-9]+/[0-9]+ us$" "$work/serve.err"
check "serve-igtl: one last line per client, its latency split" \
  grep -qE "^serve-igtl: client 127\.0\.0\.1:[0-9]+: [0-9]+ states, latency [0-9]+/[0-9]+ us: pipeline [0-9]+/[0-9]+ us, wait [0-9]+/[0-9]+ us, send [0-9]+/[0-9]+ us \(p50/p99\)$" "$work/serve.err"

# The simulated procedure itself streamed (60 s of insertion at 5x), its base sent by the
# simulated tracker over OpenIGTLink, recorded together: the recording's shape is as good as the
# simulation files' (the int16 counts and the tracker's float poses cost a few tenths of a mm).
"$flexnav" simulate --stream pty --motion scenario --seconds 60 --rate 100 --noise none --speed 5 --serve-base 0 \
  --out "$work/sim" --link "$work/ttySIM" > "$work/sim.out" 2> "$work/sim.err" &
sim_pid=$!
for _ in $(seq 300); do grep -q "^tracker:" "$work/sim.err" 2>/dev/null && [ -e "$work/ttySIM" ] && break; sleep 0.1; done
tracker_port=$(sed -n 's/^tracker: BaseToTracker on 127.0.0.1:\([0-9]*\)$/\1/p' "$work/sim.err")
"$flexnav" record --device "$work/ttySIM" --out "$work/proc.fnrec" --instrument "$work/sim/instrument.json" \
  --base-igtl "127.0.0.1:$tracker_port:BaseToTracker" > "$work/proc.json"
wait "$sim_pid"
echo "record: $(cat "$work/proc.json"); simulate: $(tail -1 "$work/sim.err")"
check "streamed procedure: every frame sent recorded (6001 less any the pty could not take), the base at 50 Hz" \
  $py -c "
import json, sys
rec = json.load(open('$work/proc.json'))
sent = json.loads(open('$work/sim.err').read().strip().splitlines()[-1])
sys.exit(0 if rec['frames'] == sent['frames_sent'] and sent['frames_sent'] + sent['frames_unsent'] == 6001
         and sent['frames_unsent'] < 60 and rec['base_poses'] >= 2900 else 1)"
"$flexnav" replay "$work/proc.fnrec" --export-csv "$work/proc.csv" > /dev/null
"$flexnav" replay "$work/proc.fnrec" --export-mha "$work/proc.seq.mha" > /dev/null
"$flexnav" import-mha "$work/proc.seq.mha" --transform BaseToTracker --out "$work/proc_base.csv" > /dev/null
shape_rms() {  # shape_rms IMU BASE: the shape's rms error against the truth, mm
  "$flexnav" shape --instrument "$work/sim/instrument.json" --imu "$1" --base "$2" --truth "$work/sim/truth_centreline.csv" \
    --out "$work/s.csv" | sed -n 's/.*against the truth .*: rms \([0-9.]*\) mm.*/\1/p'
}
files_rms=$(shape_rms "$work/sim/imu.csv" "$work/sim/base.csv")
stream_rms=$(shape_rms "$work/proc.csv" "$work/proc_base.csv")
echo "shape rms: from the files $files_rms mm, from the streamed recording and its tracked base $stream_rms mm"
check "streamed procedure: its shape within 0.5 mm rms of the files' and under 2 mm" \
  $py -c "import sys; f, s = $files_rms, $stream_rms; sys.exit(0 if s < 2.0 and s - f < 0.5 else 1)"
# Each shape's quality (issue 29). The 60 s procedure's shapes are trusted: their sensors exported OK,
# served with STATUS ShapeQuality OK. A 20 s insertion pushes the distal gyroscopes past 500 dps
# from about 4 s: its sensors' poses are exported INVALID (import-mha takes them as not usable),
# replay warns, serve-igtl's ShapeQuality turns to code 2 saying why and its FlexNav STATUS says so.
"$flexnav" import-mha "$work/proc.seq.mha" > "$work/proc_list.json"
check "streamed procedure: every sensor's pose of every shape exported OK (trusted)" json_ok "$work/proc_list.json" \
  "all(t['ok'] == t['frames'] == j['frames'] for t in j['transforms'].values())"
"$flexnav" simulate --stream pty --motion scenario --seconds 20 --seed 1 --rate 100 --noise none --speed 5 \
  --out "$work/fast_sim" --link "$work/ttyFAST" > /dev/null 2>&1 &
fast_pid=$!
for _ in $(seq 300); do [ -e "$work/ttyFAST" ] && break; sleep 0.1; done
"$flexnav" record --device "$work/ttyFAST" --out "$work/fast.fnrec" --instrument "$work/fast_sim/instrument.json" > /dev/null
wait "$fast_pid"
"$flexnav" replay "$work/fast.fnrec" --export-mha "$work/fast.seq.mha" > /dev/null 2> "$work/fast_export.err"
check "fast insertion: replay warns that most of its 171 shapes are not to be trusted, and why" \
  grep -q "^warning: 1[0-9][0-9] of 171 shapes are not to be trusted (from [0-9.]* s; .*): a gyroscope at its range's end" "$work/fast_export.err"
"$flexnav" import-mha "$work/fast.seq.mha" > "$work/fast_list.json"
check "fast insertion: the sensors' poses of the untrusted shapes INVALID, the tracked base's OK" json_ok "$work/fast_list.json" \
  "[t := j['transforms']] and t['BaseToTrackerTransform']['ok'] == 171 and
   all(t['Sensor%02dToTrackerTransform' % i]['ok'] < 20 for i in range(32))"
check "fast insertion: the file says INVALID, not MISSING" \
  test "$(grep -c '_Sensor31ToTrackerTransformStatus = INVALID$' "$work/fast.seq.mha")" -gt 150
serve_probe() {  # serve_probe REC SPEED SECONDS OUT: serve-igtl plays REC, the probe's JSON to OUT
  "$flexnav" serve-igtl --recording "$1" --port 0 --speed "$2" > /dev/null 2> "$4.err" &
  local pid=$!
  for _ in $(seq 100); do grep -q "listening on" "$4.err" 2>/dev/null && break; sleep 0.05; done
  "$probe" "$(sed -n 's/.*listening on 127.0.0.1:\([0-9]*\).*/\1/p' "$4.err" | head -1)" "$3" > "$4"
  wait "$pid"
}
serve_probe "$work/proc.fnrec" 4 4 "$work/proc_probe.json"
check "streamed procedure served: every ShapeQuality STATUS OK, 'tip sigma N mm'" json_ok "$work/proc_probe.json" \
  "print(j['quality'], j['quality_codes']) or (list(j['quality_codes']) == ['1'] and j['quality_codes']['1'] > 20 and
   j['quality'].startswith('tip sigma ') and not any('NOT TRUSTED' in c['text'] for c in j['status_changes']))"
serve_probe "$work/fast.fnrec" 1 5 "$work/fast_probe.json"
check "fast insertion served: ShapeQuality code 2 (error) 'NOT TRUSTED: tip sigma N mm: why', FlexNav's STATUS says so" \
  json_ok "$work/fast_probe.json" \
  "print(j['quality'], j['quality_codes']) or (j['quality_codes'].get('2', 0) > 5 * j['quality_codes'].get('1', 0) and
   j['quality'].startswith('NOT TRUSTED: tip sigma ') and
   any(c['code'] == 1 and c['text'].startswith('newest shape NOT TRUSTED: tip sigma ') for c in j['status_changes']))"
# Hostile peers (issue 29): a tracker whose every connection gets a TRANSFORM header announcing a
# 0xFFFFFFFF-byte body and is then held open; a client that sends a 0xFFFFFFC6-byte GET_STATUS.
hostile_peer() {  # hostile_peer server|client [PORT]: prints the port it listens on (server)
  $py -c "
import socket, struct, sys, time
def header(kind, name, size):
    return struct.pack('>H12s20sQQQ', 1, kind, name, 0, size, 0)
if sys.argv[1] == 'client':
    c = socket.create_connection(('127.0.0.1', int(sys.argv[2]))); c.sendall(header(b'GET_STATUS', b'', 0xFFFFFFC6)); time.sleep(3)
    sys.exit(0)
s = socket.socket(); s.bind(('127.0.0.1', 0)); s.listen(8); s.settimeout(0.1)
print(s.getsockname()[1], flush=True)
held, end = [], time.time() + 8
while time.time() < end:
    try: c, _ = s.accept()
    except socket.timeout: continue
    c.sendall(header(b'TRANSFORM', b'BaseToTracker', 0xFFFFFFFF)); held.append(c)
" "$@"
}
hostile_peer server > "$work/hostile.out" &
hostile_pid=$!
for _ in $(seq 100); do [ -s "$work/hostile.out" ] && break; sleep 0.05; done
"$flexnav" simulate --stream pty --noise none --sensors 32 --rate 200 --seconds 2 > "$work/hdev.out" 2> "$work/hdev.err" &
for _ in $(seq 200); do [ -s "$work/hdev.out" ] && break; sleep 0.05; done
timeout -s KILL 20 "$flexnav" record --device "$(head -1 "$work/hdev.out")" --out "$work/h.fnrec" --instrument "$instrument"   --base-igtl "127.0.0.1:$(cat "$work/hostile.out"):BaseToTracker" > "$work/h.json" 2> "$work/h.err"
check "record against a hostile tracker: exits 0 at the device's end" test $? -eq 0
check "record against a hostile tracker: 400 frames, each connection dropped and counted" json_ok "$work/h.json" \
  "j['frames'] == 400 and j['base_poses'] == 0 and j['base_drops']['bad_body_size'] >= 2"
check "record against a hostile tracker: one line per drop, naming the server and why" \
  grep -q "^OpenIGTLink server 127.0.0.1:[0-9]*: dropped: a TRANSFORM body of 4294967295 bytes (header version 1 allows 48 to 48)$" "$work/h.err"
kill "$hostile_pid" 2> /dev/null; wait "$hostile_pid" 2> /dev/null
"$flexnav" serve-igtl --recording "$work/r.fnrec" --port 0 > "$work/hserve.json" 2> "$work/hserve.err" &
serve_pid=$!
for _ in $(seq 100); do grep -q "listening on" "$work/hserve.err" 2>/dev/null && break; sleep 0.05; done
serve_port=$(sed -n 's/.*listening on 127.0.0.1:\([0-9]*\).*/\1/p' "$work/hserve.err" | head -1)
hostile_peer client "$serve_port" &
"$probe" "$serve_port" 2.0 > "$work/hprobe.json"
wait "$serve_pid"
check "serve-igtl with a hostile client: exits at the recording's end" test $? -eq 0
check "serve-igtl with a hostile client: the probe still gets the shapes" json_ok "$work/hprobe.json" "j['counts']['POLYDATA'] > 20"
check "serve-igtl with a hostile client: dropped and counted" json_ok "$work/hserve.json" \
  "j['client_drops']['bad_body_size'] == 1 and j['clients_accepted'] == 2"
check "serve-igtl with a hostile client: one line naming it and why" \
  grep -q "^OpenIGTLink client 127.0.0.1:[0-9]*: dropped: a GET_STATUS body of 4294967238 bytes (header version 1 allows 0 to 0)$" "$work/hserve.err"
wait

expect_error "simulate: --serve-base without the scenario" "--serve-base needs --motion scenario" \
  simulate --stream pty --serve-base 0 --seconds 1

# A tracker whose every 4th pose lies (a zero matrix, scaled 1000x, 3.4e38 mm, NaN, stamped 3 years
# ahead) and that stops after 2 s of the device's 7 (the warning comes 2 s later): record keeps only the poses, counts each lie,
# warns on stderr when the poses stop; the PLUS export of the recording reads back.
"$flexnav" simulate --stream pty --noise none --sensors 32 --rate 200 --seconds 7 > "$work/dev2.out" 2> "$work/dev2.err" &
for _ in $(seq 200); do [ -s "$work/dev2.out" ] && break; sleep 0.05; done
"$sender" --speed 20 --seconds 2 --lie-every 4 > "$work/liar_sender.out" &
sender_pid=$!
for _ in $(seq 100); do [ -s "$work/liar_sender.out" ] && break; sleep 0.05; done
port=$(awk '/^port/ {print $2}' "$work/liar_sender.out")
"$flexnav" record --device "$(head -1 "$work/dev2.out")" --out "$work/liar.fnrec" --instrument "$instrument" \
  --base-igtl "127.0.0.1:$port:BaseToTracker" > "$work/liar_record.json" 2> "$work/liar_record.err"
wait "$sender_pid"
echo "record: $(cat "$work/liar_record.json")"
check "record: the lying tracker's poses refused by reason, the rest kept" json_ok "$work/liar_record.json" \
  "[r := j['base']['refused'], b := j['base']] and b['received'] >= 40 and r['not_rigid'] >= 4 and r['beyond_1km'] >= 2 and
   r['not_finite'] >= 2 and r['stamp_off_clock'] >= 2 and j['base_poses'] == b['poses'] and
   b['poses'] + r['not_rigid'] + r['beyond_1km'] + r['not_finite'] + r['stamp_off_clock'] == b['received']"
check "record: one warning when the poses stopped" grep -qx "record: base 127.0.0.1:$port:BaseToTracker: no pose for 2 s (not connected; [0-9]* used, .* refused)" "$work/liar_record.err"
"$flexnav" replay "$work/liar.fnrec" --export-mha "$work/liar.seq.mha" --every-ms 250 > /dev/null
check "replay: the PLUS export of the lying tracker's recording reads back (every pose rigid, within 1 km)" \
  "$flexnav" import-mha "$work/liar.seq.mha" --transform BaseToTracker --out "$work/liar_base.csv"

# A device whose frames lie (64, 1 and 33 sensors among 32, jumps, a stamp back: tests/ui/lying_device.py),
# then goes silent for 2 s, then hangs up: serve-igtl goes on, counts the lies, and its STATUS turns
# NOT_READY within 1 s of the silence and of the hang-up, saying why.
$py "$(dirname "$0")/lying_device.py" --lies --seconds 2 --silent 2 > "$work/liar_device.out" &
liar_pid=$!
for _ in $(seq 100); do [ -s "$work/liar_device.out" ] && break; sleep 0.05; done
"$flexnav" serve-igtl --device "tcp://127.0.0.1:$(awk '/^port/ {print $2}' "$work/liar_device.out")" --instrument "$instrument" \
  --port 0 --seconds 6.5 > "$work/liar_serve.json" 2> "$work/liar_serve.err" &
serve_pid=$!
for _ in $(seq 100); do grep -q "listening on" "$work/liar_serve.err" 2>/dev/null && break; sleep 0.05; done
serve_port=$(sed -n 's/.*listening on 127.0.0.1:\([0-9]*\).*/\1/p' "$work/liar_serve.err" | head -1)
"$probe" "$serve_port" 6 > "$work/liar_probe.json"
wait "$serve_pid"
check "serve-igtl: a 33-sensor frame does not end it (exit 0 at --seconds)" test $? -eq 0
wait "$liar_pid"
echo "serve-igtl: $(cat "$work/liar_serve.json")"
check "serve-igtl: the lies counted" json_ok "$work/liar_serve.json" \
  "j['frames'] == 396 and j['wrong_sensors'] == 3 and j['time_backwards'] == 1 and j['sequence_jumps'] == 11"
check "probe: STATUS OK while frames come, NOT_READY within 1 s of the silence and of the hang-up, saying why" $py -c "
import json, sys
changes = json.load(open('$work/liar_probe.json'))['status_changes']
times = {l.split()[0]: float(l.split()[-1]) for l in open('$work/liar_device.out') if not l.startswith('port')}
print(changes, times)
silent = [c for c in changes if c['code'] == 13 and c['text'].startswith('no frame for')]
gone = [c for c in changes if c['code'] == 13 and c['text'].startswith('the device hung up')]
ok = any(c['code'] == 1 and 'frames ' in c['text'] for c in changes)
sys.exit(0 if ok and silent and gone and 0 < silent[0]['unix_s'] - times['silent'] < 1.0 and
         0 < gone[0]['unix_s'] - times['hung'] < 1.0 else 1)"

expect_error "serve-igtl without a source" "give --device DEV or --recording REC" serve-igtl
expect_error "serve-igtl --device without an instrument" "--device needs --instrument" serve-igtl --device /dev/null
expect_error "serve-igtl: a bad bind address" "not an IPv4 address" serve-igtl --recording "$work/r.fnrec" --bind localhost
expect_error "serve-igtl: --set with a long name" "an OpenIGTLink name has 1 to 20 characters" \
  serve-igtl --recording "$work/r.fnrec" --set "ModelToTrackerTransform=$work/none.json"
expect_error "serve-igtl: --base-igtl with a recording" "--base-igtl goes with --device" \
  serve-igtl --recording "$work/r.fnrec" --base-igtl 127.0.0.1:1:Base
expect_error "record: a malformed --base-igtl" "is not HOST:PORT:NAME" \
  record --device /dev/null --out "$work/x.fnrec" --base-igtl 127.0.0.1:18944
check "record: nothing written for a malformed --base-igtl" test ! -e "$work/x.fnrec"
finish igtl
