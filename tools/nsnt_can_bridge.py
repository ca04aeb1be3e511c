#!/usr/bin/env python3
"""nsnt-can-bridge: the PC side of the nsnt CAN link (docs/can.md).

  bridge   LCM <-> CAN: camera poses (nsnt.vision_t on --camera-channel) go out
           as camera_pose + camera_pose_time, the capture time stated in the
           DSP clock by a least-squares fit over the DSP's heartbeats; the DSP's
           telemetry comes back as NSNT_STATUS / NSNT_ESTIMATE / NSNT_REFERENCE /
           NSNT_COMMAND (docs/lcm.md); heartbeat_pc every 100 ms.
  arm, start, stop, estop, rearm, set
           one operator frame (counter and CRC as docs/can.md says), then wait
           for the next heartbeat_dsp and report the DSP's state.

Transports (python-can):
  --interface socketcan --channel can0        (ip link set can0 up type can bitrate 1000000)
  --interface slcan --channel /dev/ttyACM0 --bitrate 1000000

Examples:
  nsnt_can_bridge.py --interface socketcan --channel can0 bridge
  nsnt_can_bridge.py --interface slcan --channel /dev/ttyACM0 arm
  nsnt_can_bridge.py --interface socketcan --channel can0 start --trajectory 0
  nsnt_can_bridge.py --interface socketcan --channel can0 set 3 0.25

Exit status of the operator commands: 0 the DSP reports the expected state,
1 it reports another state, 2 bad arguments or transport, 3 no heartbeat_dsp
within --timeout.
"""
import argparse
import os
import sys
import time
from pathlib import Path

import can

TOOLS_DIR = Path(__file__).resolve().parent
sys.path.insert(0, str(TOOLS_DIR))

from nsnt_can.bridge import DSP_STATES, HEARTBEAT_TIMEOUT_S, Bridge  # noqa: E402
from nsnt_can.frames import Codec, Counters, FrameError, ReceiveCounters  # noqa: E402
from nsnt_can.transport import INTERFACES, open_bus  # noqa: E402

DEFAULT_COUNTER_FILE = Path(os.environ.get("XDG_STATE_HOME", Path.home() / ".local/state")) \
    / "nsnt-can-bridge/counters.json"
DEFAULT_TYPES_DIR = TOOLS_DIR.parent / "build/lcmtypes/python"

# operator subcommand -> (operator_command.command value, DSP states that mean it was taken)
OPERATOR = {
    "arm": (1, {"armed"}),
    "start": (2, {"running"}),
    "stop": (3, {"stopping", "disarmed"}),
    "estop": (4, {"stopping", "disarmed", "latched"}),
    "rearm": (5, {"disarmed", "armed"}),
}

EXIT_OK, EXIT_OTHER_STATE, EXIT_USAGE, EXIT_NO_HEARTBEAT = 0, 1, 2, 3


def parse_args(argv):
    p = argparse.ArgumentParser(prog="nsnt_can_bridge.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--interface", choices=INTERFACES, default="socketcan",
                   help="python-can interface (virtual: in-process, for tests)")
    p.add_argument("--channel", default="can0", help="SocketCAN interface name or slcan tty")
    p.add_argument("--bitrate", type=int, default=1000000, help="slcan bit rate [bit/s] (default 1000000)")
    p.add_argument("--timeout", type=float, default=1.0,
                   help="operator commands: seconds to wait for heartbeat_dsp (default 1.0)")
    p.add_argument("--counter-file", type=Path, default=DEFAULT_COUNTER_FILE,
                   help=f"where the operator commands' next counters are kept (default {DEFAULT_COUNTER_FILE})")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    b = sub.add_parser("bridge", help="LCM <-> CAN until interrupted")
    b.add_argument("--lcm-url", default="", help="LCM provider URL (default: LCM's own default)")
    b.add_argument("--types", type=Path, default=Path(os.environ.get("NSNT_LCMTYPES_PYTHON_DIR", DEFAULT_TYPES_DIR)),
                   help="folder of the generated Python package nsnt (default build/lcmtypes/python)")
    b.add_argument("--camera-channel", default="NSNT_VISION",
                   help="nsnt.vision_t input; capture_utime in host wall-clock µs (the bus timestamps' clock)")
    for name in ("status", "estimate", "reference", "command"):
        b.add_argument(f"--{name}-channel", default=f"NSNT_{name.upper()}", help=f"output channel (default NSNT_{name.upper()})")
    b.add_argument("--window", type=int, default=300, help="heartbeats in the time-sync fit (default 300, 30 s)")
    b.add_argument("--can-log", type=Path, help="also write every frame to FILE in candump log format")

    for name, (_, states) in OPERATOR.items():
        o = sub.add_parser(name, help=f"operator_command {name}; expects the DSP {' or '.join(sorted(states))}")
        if name == "start":
            o.add_argument("--trajectory", type=int, required=True, help="trajectory ID, 0..255 (an image runs trajectory 0, its scenario's reference: docs/can.md)")
            o.add_argument("--at-us", type=int,
                           help="DSP clock time [µs] of trajectory time 0 (default: the DSP's clock from its "
                                "next heartbeat plus --lead-ms)")
            o.add_argument("--lead-ms", type=float, default=500.0, help="start this long after now (default 500)")
    s = sub.add_parser("set", help="parameter_write; the DSP takes it at standstill only")
    s.add_argument("param", type=int, metavar="PARAM", help="parameter ID, 0..65535 (the firmware's parameter table)")
    s.add_argument("value", type=float, metavar="VALUE", help="value, in the parameter's unit")
    return p.parse_args(argv)


def dsp_before(t_us, ref_us):
    """True when DSP clock time t_us comes before ref_us (32-bit µs clock, wrap-safe)."""
    return 0 < (ref_us - t_us) % (1 << 32) < (1 << 31)


def wait_heartbeat(bus, codec, timeout_s, seen):
    """The next valid heartbeat_dsp (signals, host timestamp) within timeout_s, or None.
    Every other valid frame goes into `seen` (name -> signals)."""
    end = time.monotonic() + timeout_s
    counters = ReceiveCounters()
    while True:
        left = end - time.monotonic()
        if left <= 0:
            return None
        msg = bus.recv(left)
        if msg is None:
            return None
        try:
            name, values = codec.decode(msg.arbitration_id, bytes(msg.data), msg.is_extended_id)
            counters.check(name, int(values["counter"]))
        except FrameError as err:
            print(f"ignored: {err}", file=sys.stderr)
            continue
        if name == "heartbeat_dsp":
            return values, msg.timestamp
        seen[name] = values


def operator(args, bus, codec):
    counters = Counters(args.counter_file)
    seen = {}
    if args.command == "set":
        name, signals, expected = "parameter_write", {"parameter_id": args.param, "value": args.value}, None
    else:
        value, expected = OPERATOR[args.command]
        name, signals = "operator_command", {"command": value, "trajectory_id": 0, "start_at_us": 0}
        if args.command == "start":
            at_us = args.at_us
            if at_us is None:
                hb = wait_heartbeat(bus, codec, args.timeout, seen)
                if hb is None:
                    print(f"no heartbeat_dsp within {args.timeout} s: the DSP clock is unknown; give --at-us",
                          file=sys.stderr)
                    return EXIT_NO_HEARTBEAT
                values, rx_s = hb
                at_us = (int(values["dsp_time_us"]) + int((time.time() - rx_s) * 1e6 + args.lead_ms * 1e3)) % (1 << 32)
            signals.update(trajectory_id=args.trajectory, start_at_us=at_us)
    data = codec.encode(name, signals, counters.take(name))
    bus.send(can.Message(arbitration_id=codec.message(name).frame_id, data=data, is_extended_id=False))
    print(f"sent {name} {signals} counter {(data[1] & 0x0F)} crc 0x{data[0]:02X}")
    hb = wait_heartbeat(bus, codec, args.timeout, seen)
    # A start releases the drives at its t = 0 on the DSP clock: until then
    # the DSP reports armed. Judge the first heartbeat sent at or after it.
    while hb is not None and args.command == "start" and dsp_before(int(hb[0]["dsp_time_us"]), at_us):
        hb = wait_heartbeat(bus, codec, args.timeout, seen)
    if hb is None:
        print(f"no heartbeat_dsp within {args.timeout} s: result unknown", file=sys.stderr)
        return EXIT_NO_HEARTBEAT
    state = DSP_STATES.get(int(hb[0]["state"]), str(hb[0]["state"]))
    print(f"DSP state: {state}")
    if "telemetry_rejects" in seen:
        print("DSP refusals so far: " + ", ".join(f"{k} {v}" for k, v in seen["telemetry_rejects"].items()
                                                   if k.startswith("rejected_")))
    if expected is None:
        return EXIT_OK
    if state not in expected:
        print(f"{args.command}: the DSP reports {state}, expected {' or '.join(sorted(expected))}", file=sys.stderr)
        return EXIT_OTHER_STATE
    return EXIT_OK


def run_bridge(args, bus, codec):
    try:
        import lcm
    except ImportError as err:
        print(f"bridge needs the lcm Python package: {err}", file=sys.stderr)
        return EXIT_USAGE
    if not (args.types / "nsnt").is_dir():
        print(f"--types {args.types}: no generated package nsnt there (build the project, or give the folder)",
              file=sys.stderr)
        return EXIT_USAGE
    sys.path.insert(0, str(args.types))
    import nsnt
    channels = {"camera": args.camera_channel, "status": args.status_channel, "estimate": args.estimate_channel,
                "reference": args.reference_channel, "command": args.command_channel}
    from nsnt_can.timesync import DspClockFit
    log = open(args.can_log, "w") if args.can_log else None
    # The bridge's counters (camera, heartbeat) live in memory: the counter file is the operator commands'.
    bridge = Bridge(bus, lcm.LCM(args.lcm_url), nsnt, channels, codec=codec,
                    fit=DspClockFit(args.window), can_log=log, iface_name=args.channel)
    linked = False
    try:
        while True:
            bridge.poll(0.01)
            alive = bridge.last_heartbeat_dsp_s is not None and \
                time.time() - bridge.last_heartbeat_dsp_s <= HEARTBEAT_TIMEOUT_S
            if alive != linked:
                linked = alive
                print(f"link {'up, DSP ' + str(bridge.dsp_state) if alive else 'lost (no heartbeat_dsp for 300 ms)'}",
                      file=sys.stderr)
    except KeyboardInterrupt:
        return EXIT_OK
    finally:
        if log:
            log.close()


def main(argv=None):
    args = parse_args(argv)
    codec = Codec()
    try:
        bus = open_bus(args.interface, args.channel, args.bitrate, codec.ids(sender="DSP"))
    except (RuntimeError, ValueError) as err:
        print(f"nsnt-can-bridge: {err}", file=sys.stderr)
        return EXIT_USAGE
    try:
        if args.command == "bridge":
            return run_bridge(args, bus, codec)
        try:
            return operator(args, bus, codec)
        except ValueError as err:
            print(f"nsnt-can-bridge: {err}", file=sys.stderr)
            return EXIT_USAGE
    finally:
        bus.shutdown()


if __name__ == "__main__":
    sys.exit(main())
