#!/usr/bin/env python3
"""UDP echo and ping between two testbed hosts: the loss and round-trip times that
netfault.sh's rules give (docs/deploy.md, "Faults in the kernel"). There is no ping on the
machine, and ICMP would not match the rules, which take the UDP ports of DDS data.

  udp_probe.py echo PORT SECONDS           answer every datagram on PORT for SECONDS
  udp_probe.py ping HOST PORT COUNT [GAP]  COUNT numbered datagrams, GAP s apart (0.01); prints
                                           one JSON line: sent, received, loss, rtt_ms min/p50/p90
"""
import json
import select
import socket
import sys
import time


def echo(port, seconds):
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("0.0.0.0", port))
    end = time.monotonic() + seconds
    while (left := end - time.monotonic()) > 0:
        sock.settimeout(left)
        try:
            data, peer = sock.recvfrom(2048)
        except socket.timeout:
            break
        sock.sendto(data, peer)


def ping(host, port, count, gap):
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.connect((host, port))
    # Until the echo answers (it may still be starting): a datagram it never saw is not loss.
    sock.settimeout(0.1)
    for _ in range(100):
        sock.send(b"hello")
        try:
            if sock.recv(2048) == b"hello":
                break
        except (socket.timeout, ConnectionRefusedError):
            pass
    else:
        sys.exit(f"udp_probe: no echo from {host}:{port}")
    sent = {}
    rtts = []
    i = 0
    # Sends on a fixed schedule and reads replies in between, so that a delayed reply never holds
    # up the next datagram; waits 3 s after the last one for the stragglers (a loaded machine
    # answers late, which is not loss).
    start = time.monotonic()
    end = start + (count - 1) * gap + 3.0
    while (now := time.monotonic()) < end:
        if i < count and now >= start + i * gap:
            sent[i] = now
            sock.send(str(i).encode())
            i += 1
            continue
        wake = start + i * gap if i < count else end
        if select.select([sock], [], [], max(0.0, wake - now))[0]:
            try:
                data = sock.recv(2048)
            except ConnectionRefusedError:
                continue
            if data.isdigit() and int(data) in sent:
                rtts.append((time.monotonic() - sent.pop(int(data))) * 1e3)
    rtts.sort()

    def pct(p):
        return round(rtts[min(len(rtts) - 1, int(p * len(rtts)))], 3) if rtts else None

    print(json.dumps({"sent": count, "received": len(rtts),
                      "loss": round(1 - len(rtts) / count, 4),
                      "rtt_ms_min": pct(0), "rtt_ms_p50": pct(0.5), "rtt_ms_p90": pct(0.9)}))


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "echo":
        echo(int(sys.argv[2]), float(sys.argv[3]))
    elif len(sys.argv) in (5, 6) and sys.argv[1] == "ping":
        ping(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]),
             float(sys.argv[5]) if len(sys.argv) == 6 else 0.01)
    else:
        sys.exit(__doc__)
