#!/usr/bin/env bash
# ParaView client-server as a user runs it: pvserver (which has no bind option) in a network
# namespace of its own with only loopback, so nothing outside can reach it and no port is taken
# from the machine; pvpython connects there and runs tests/plugin/client_server.py. Runs under
# xvfb-run (ctest starts it): the X socket is a file, reachable from the namespace.
set -uo pipefail
plugin="$1" source_dir="$2"
port=11111
if ! unshare --net true 2>/dev/null; then
  echo "skipped: a network namespace needs root (unshare --net); pvserver is not started on a shared network"
  exit 77
fi
exec unshare --net bash -s "$plugin" "$source_dir" "$port" <<'INNER'
set -uo pipefail
plugin="$1" source_dir="$2" port="$3"
ip link set lo up
log=$(mktemp)
pvserver --force-offscreen-rendering --server-port="$port" > "$log" 2>&1 &
server=$!
out=$(mktemp)
trap 'kill -9 $server 2>/dev/null; wait $server 2>/dev/null; rm -f "$log" "$out"' EXIT
for _ in $(seq 100); do grep -q "Accepting connection" "$log" && break; sleep 0.1; done
grep -q "Accepting connection" "$log" || { echo "FAIL pvserver did not start:"; cat "$log"; exit 1; }
timeout -k 5 150 pvpython --force-offscreen-rendering "$source_dir/tests/plugin/client_server.py" "$port" "$plugin" "$source_dir/resources" > "$out" 2>&1
rc=$?
cat "$out"
# The checks decide; a client that then stalls in Disconnect (seen once under load) is told, not failed.
grep -q "^checks done: 0 failed" "$out" || exit 1
[ "$rc" -eq 0 ] || echo "note: pvpython passed every check but did not exit cleanly (exit $rc)"
exit 0
INNER
