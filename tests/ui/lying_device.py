#!/usr/bin/env python3
"""A device on TCP for the command-line tests: FlexNav wire frames (docs/protocol.md) of a chain of
--sensors at 200 Hz, some of which lie (--lies): frames of 64, 1 and 33 sensors, a sequence that
jumps, time stamps that go back. Prints "port N", serves one client, sends --seconds of frames
paced at the rate, then stays silent with the connection open for --silent seconds (printing
"silent UNIX_S" as it starts), then hangs up ("hung up UNIX_S")."""
import argparse, socket, struct, sys, time

def crc16(data):
    crc = 0xFFFF
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc

def frame(sequence, t_us, sensors):
    body = struct.pack('<BBHIBB', 1, 1, sequence & 0xFFFF, t_us & 0xFFFFFFFF, sensors, 0)
    body += struct.pack('<%dh' % (9 * sensors), *([0, 0, 4096, 0, 0, 0, 200, 0, -400] * sensors))
    return b'\xa5\x5a' + body + struct.pack('<H', crc16(body))

def lie(k, sequence, t_us, sensors):
    """The k-th frame as sent: the lies fall in the first second."""
    if k in (50, 51, 52):
        return sequence, t_us, (64, 1, 33)[k - 50]
    if 100 <= k < 110:
        return sequence + 7000 * (k - 99), t_us, sensors  # the sequence jumps, the clock steps on
    if k == 150:
        return sequence, t_us - 1_000_000, sensors  # stamped a second back
    return sequence, t_us, sensors

def main():
    a = argparse.ArgumentParser()
    a.add_argument('--sensors', type=int, default=32)
    a.add_argument('--seconds', type=float, default=2.0)
    a.add_argument('--silent', type=float, default=0.0)
    a.add_argument('--lies', action='store_true')
    o = a.parse_args()
    server = socket.socket()
    server.bind(('127.0.0.1', 0))
    server.listen(1)
    print('port', server.getsockname()[1], flush=True)
    client, _ = server.accept()
    server.close()  # a reconnect finds nobody
    start = time.monotonic()
    frames = int(o.seconds * 200)
    for k in range(frames):
        sequence, t_us, sensors = (lie if o.lies else lambda k, *f: f)(k, k, 5000 * k, o.sensors)
        client.sendall(frame(sequence, t_us, sensors))
        delay = start + (k + 1) / 200.0 - time.monotonic()
        if delay > 0:
            time.sleep(delay)
    print('silent %.3f' % time.time(), flush=True)
    time.sleep(o.silent)
    print('hung up %.3f' % time.time(), flush=True)
    client.close()

if __name__ == '__main__':
    main()
