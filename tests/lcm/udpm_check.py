#!/usr/bin/env python3
"""LCM over UDP multicast (udpm), received by a Python subscriber.

  udpm_check.py replay --types DIR --url URL --logplayer EXE LOG
      lcm-logplayer replays LOG (written by nsnt-sim) to URL; what arrives must
      be the log's events in order, byte for byte, decodable with the
      generated types, with at most 2 % lost to UDP on a busy machine.
  udpm_check.py live --types DIR --url URL --sim EXE --scenario YAML LOG
      nsnt-sim streams a run to URL while writing LOG; every message received
      must be one of LOG's, decode, and come in time order per channel.

Run it inside tests/lcm/loopback_netns.sh: the URL's multicast then stays on
an isolated loopback. Exit status 0 when every check passed, 1 otherwise.
"""

from __future__ import annotations

import argparse
import select
import subprocess
import sys
import time
from pathlib import Path

PERIOD_CHANNELS = ("NSNT_STATE", "NSNT_REFERENCE", "NSNT_COMMAND", "NSNT_ESTIMATE", "NSNT_STATUS")
DRAIN_S = 1.0        # keep listening this long after the sender exited
SENDER_TIMEOUT_S = 60.0


def subscribe_all(lc) -> list[tuple[str, bytes]]:
    """Subscribes lc to every channel and returns the list it fills with (channel, bytes).
    Call it before the sender starts: LCM's udpm joins the group only at the
    first subscription, and what was sent before is lost to this receiver."""
    got: list[tuple[str, bytes]] = []
    lc.subscribe(".*", lambda channel, data: got.append((channel, bytes(data))))
    return got


def receive_while(lc, got: list[tuple[str, bytes]], proc: subprocess.Popen) -> list[tuple[str, bytes]]:
    """Handles lc (subscribed by subscribe_all into got) until proc has exited and the socket is quiet."""
    deadline = time.monotonic() + SENDER_TIMEOUT_S
    quiet_since = None
    while time.monotonic() < deadline:
        ready, _, _ = select.select([lc.fileno()], [], [], 0.05)
        if ready:
            lc.handle()
            quiet_since = None
        elif proc.poll() is not None:
            quiet_since = quiet_since or time.monotonic()
            if time.monotonic() - quiet_since > DRAIN_S:
                break
    if proc.poll() is None:
        proc.kill()
        raise SystemExit(f"FAILED: {proc.args[0]} still running after {SENDER_TIMEOUT_S:.0f} s")
    return got


def read_log(lcm, path: Path) -> list[tuple[str, bytes, int]]:
    return [(e.channel, bytes(e.data), e.timestamp) for e in lcm.EventLog(str(path), "r")]


def decoder(nsnt):
    types = {"NSNT_STATE": nsnt.state_t, "NSNT_REFERENCE": nsnt.reference_t,
             "NSNT_COMMAND": nsnt.command_t, "NSNT_ESTIMATE": nsnt.estimate_t,
             "NSNT_STATUS": nsnt.run_status_t, "NSNT_VISION": nsnt.vision_t}
    return lambda channel, data: types[channel].decode(data)


def check_replay(args, lcm, nsnt) -> list[str]:
    logged = read_log(lcm, args.log)
    lc = lcm.LCM(args.url)
    got = subscribe_all(lc)
    proc = subprocess.Popen([str(args.logplayer), "--speed", str(args.speed), "--lcm-url", args.url,
                             str(args.log)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    got = receive_while(lc, got, proc)
    failures = []
    if proc.returncode != 0:
        failures.append(f"lcm-logplayer exited {proc.returncode}: {proc.stderr.read().decode()}")
    decode = decoder(nsnt)
    for channel, data in got:
        decode(channel, data)  # raises on a bad message
    # Every message that arrives must be a logged one, byte for byte and in
    # order. UDP may drop a few when the machine is busy (ctest -j): allow
    # 2 %, which a broken replay (wrong order, bytes, channels) cannot hide in.
    expected = [(c, d) for c, d, _ in logged]
    position = 0
    for index, message in enumerate(got):
        while position < len(expected) and expected[position] != message:
            position += 1
        if position == len(expected):
            failures.append(f"message {index} ({message[0]}) is not the next logged one, in order")
            break
        position += 1
    if len(got) < 0.98 * len(expected):
        failures.append(f"received {len(got)} messages, the log has {len(expected)} (more than 2 % lost)")
    print(f"udpm_check replay: {len(got)} of {len(logged)} events received at {args.speed}x")
    return failures


def check_live(args, lcm, nsnt) -> list[str]:
    lc = lcm.LCM(args.url)
    got = subscribe_all(lc)
    proc = subprocess.Popen([str(args.sim), str(args.scenario), "--ideal", "--duration", str(args.duration),
                             "--quiet", "--lcm", args.url, "--lcm-log", str(args.log)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    got = receive_while(lc, got, proc)
    failures = []
    if proc.returncode != 0:
        failures.append(f"nsnt-sim exited {proc.returncode}: {proc.stderr.read().decode()}")
        return failures
    logged = {(c, d) for c, d, _ in read_log(lcm, args.log)}
    decode = decoder(nsnt)
    last_utime: dict[str, int] = {}
    for channel, data in got:
        if (channel, data) not in logged:
            failures.append(f"a {channel} message that nsnt-sim did not log")
            continue
        utime = decode(channel, data).utime
        if utime <= last_utime.get(channel, -1):
            failures.append(f"{channel}: utime {utime} after {last_utime[channel]}")
        last_utime[channel] = utime
    missing = [c for c in PERIOD_CHANNELS if c not in last_utime]
    if missing:
        failures.append(f"nothing received on {', '.join(missing)}")
    # nsnt-sim runs ~2000x faster than real time, so a burst can overrun the
    # subscriber's socket buffer: UDP drops are expected, wrong data is not.
    print(f"udpm_check live: received {len(got)} of {len(logged)} messages "
          f"(unpaced run: drops are UDP's, not errors)")
    return failures


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="mode", required=True)
    for name in ("replay", "live"):
        p = sub.add_parser(name)
        p.add_argument("--types", type=Path, required=True)
        p.add_argument("--url", required=True)
        p.add_argument("log", type=Path)
    sub.choices["replay"].add_argument("--logplayer", type=Path, required=True)
    sub.choices["replay"].add_argument("--speed", type=float, default=5.0)
    sub.choices["live"].add_argument("--sim", type=Path, required=True)
    sub.choices["live"].add_argument("--scenario", type=Path, required=True)
    sub.choices["live"].add_argument("--duration", type=float, default=5.0)
    args = parser.parse_args()
    sys.path.insert(0, str(args.types))
    import lcm  # noqa: E402
    import nsnt  # noqa: E402

    failures = check_replay(args, lcm, nsnt) if args.mode == "replay" else check_live(args, lcm, nsnt)
    for line in failures[:30]:
        print("FAILED:", line)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
