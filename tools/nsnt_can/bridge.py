"""LCM ⇄ CAN: camera poses from LCM out as camera_pose + camera_pose_time
frames (capture time in the DSP clock), telemetry frames back as the nsnt LCM
messages (docs/lcm.md), heartbeat_pc every 100 ms, heartbeat_dsp into the clock
fit. One loop, no threads: poll() does one round."""
import math
import sys
import time

import can

from .frames import Codec, Counters, FrameError, ReceiveCounters
from .timesync import DspClockFit

HEARTBEAT_PERIOD_S = 0.1
# Each side treats the other as gone after 3 periods without a valid heartbeat.
HEARTBEAT_TIMEOUT_S = 3 * HEARTBEAT_PERIOD_S
DSP_STATES = {0: "init", 1: "disarmed", 2: "armed", 3: "running", 4: "stopping", 5: "latched"}


def candump_line(msg, iface):
    """One frame in the candump log format: (time) iface id#data."""
    return f"({msg.timestamp:.6f}) {iface} {msg.arbitration_id:03X}#{bytes(msg.data).hex().upper()}\n"


class Bridge:
    def __init__(self, bus, lc, nsnt_types, channels, codec=None, counters=None, fit=None,
                 can_log=None, iface_name="can0", clock=time.time):
        """bus: a python-can bus; lc: an lcm.LCM; nsnt_types: the generated package `nsnt`;
        channels: LCM channel names, keys camera (vision_t in), estimate, reference, command, status (out).
        clock: the host clock of the camera capture times and of the bus timestamps."""
        self.bus, self.lc, self.types, self.channels = bus, lc, nsnt_types, channels
        self.codec = codec or Codec()
        self.counters = counters or Counters()
        self.fit = fit or DspClockFit()
        self.can_log, self.iface_name, self.clock = can_log, iface_name, clock
        self.latest = {}          # message name -> last decoded signals
        self.joints_rad = {}      # trailer index -> last beta from telemetry_joints (one group per frame)
        self.period = 0           # telemetry_status frames received
        self.dsp_state = None
        self.last_heartbeat_dsp_s = None
        self.next_heartbeat_pc_s = 0.0
        self.received_counters = ReceiveCounters()
        self.refused = 0
        self.camera_sent = 0
        self.camera_dropped = 0
        lc.subscribe(channels["camera"], self._on_camera)

    # --- PC -> DSP ---------------------------------------------------------
    def send(self, name, signals, counter=None):
        """Encode and send one frame; counter: the message's next one unless given."""
        data = self.codec.encode(name, signals, self.counters.take(name) if counter is None else counter)
        msg = can.Message(arbitration_id=self.codec.message(name).frame_id, data=data, is_extended_id=False)
        self.bus.send(msg)
        if self.can_log:
            msg.timestamp = self.clock()
            self.can_log.write(candump_line(msg, self.iface_name))
        return data

    def _on_camera(self, channel, payload):
        pose = self.types.vision_t.decode(payload)
        if not self.fit.ready():
            self.camera_dropped += 1  # no DSP clock yet: a capture time cannot be stated
            return
        heading = math.atan2(math.sin(pose.theta_rad), math.cos(pose.theta_rad))
        frames = (("camera_pose", {"x": pose.x_m, "y": pose.y_m, "heading": heading}),
                  ("camera_pose_time", {"capture_time_us": self.fit.dsp_time_us32(pose.capture_utime * 1e-6)}))
        try:
            for name, signals in frames:
                self.codec.encode(name, signals, 0)
        except ValueError as err:
            self.camera_dropped += 1  # outside the frame's range: not sent, rather than saturated
            self.warn(f"camera pose on {channel} not sent: {err}")
            return
        # Both halves with the same counter (the receiver pairs them by counter).
        counter = self.counters.take("camera_pose")
        self.counters.take("camera_pose_time")
        for name, signals in frames:
            self.send(name, signals, counter)
        self.camera_sent += 1

    def warn(self, text):
        print(f"nsnt-can-bridge: {text}", file=sys.stderr)

    def heartbeat_due(self, now_s):
        if now_s >= self.next_heartbeat_pc_s:
            self.send("heartbeat_pc", {})
            self.next_heartbeat_pc_s = now_s + HEARTBEAT_PERIOD_S

    # --- DSP -> PC ---------------------------------------------------------
    def receive(self, msg):
        """One received frame: decoded, checked, folded into the LCM outputs."""
        if self.can_log:
            self.can_log.write(candump_line(msg, self.iface_name))
        try:
            name, values = self.codec.decode(msg.arbitration_id, bytes(msg.data), msg.is_extended_id)
            self.received_counters.check(name, int(values["counter"]))
        except FrameError:
            self.refused += 1
            return None
        self.latest[name] = values
        if name == "heartbeat_dsp":
            self.fit.add(msg.timestamp, values["dsp_time_us"])
            self.dsp_state = DSP_STATES.get(int(values["state"]), str(values["state"]))
            self.last_heartbeat_dsp_s = msg.timestamp
        elif name == "telemetry_joints":
            self.joints_rad.update({int(k[5:]): float(v) for k, v in values.items() if k.startswith("beta_")})
        elif name == "telemetry_status":
            self.period += 1
            self._publish_status(msg.timestamp)
        elif name == "telemetry_estimate":
            self._publish_estimate(msg.timestamp)
        elif name == "telemetry_reference":
            self._publish_reference(msg.timestamp)
        elif name == "telemetry_command":
            self._publish_command(msg.timestamp)
        return name

    def _get(self, name, signal, default=math.nan):
        return float(self.latest.get(name, {}).get(signal, default))

    def _stamp(self, lcm_msg, host_s):
        lcm_msg.utime = int(round(host_s * 1e6))
        lcm_msg.period = self.period

    def _publish_status(self, host_s):
        s = self.types.run_status_t()
        self._stamp(s, host_s)
        st = self.latest["telemetry_status"]
        s.mode = self.types.run_status_t.MODE_REALISTIC
        s.status, s.faults, s.jackknife = int(st["status"]), int(st["faults"]), int(st["jackknife_joints"])
        s.stop_factor = self._get("telemetry_wheels", "stop_factor")
        s.target_faults = int(st["target_faults"])
        s.drive_factor = math.nan  # not on the bus
        s.e_theta_rad = self._get("telemetry_error", "e_heading")
        s.e_x_m = self._get("telemetry_error", "e_x")
        s.e_y_m = self._get("telemetry_error", "e_y")
        s.e_pos_m = math.hypot(s.e_x_m, s.e_y_m)
        s.amplification = math.nan  # not on the bus
        self.lc.publish(self.channels["status"], s.encode())

    def _publish_estimate(self, host_s):
        e = self.types.estimate_t()
        self._stamp(e, host_s)
        est = self.latest["telemetry_estimate"]
        e.ideal = False
        e.theta_N_rad, e.x_N_m, e.y_N_m = float(est["heading"]), float(est["x"]), float(est["y"])
        joints = self.joints_rad
        n = max(joints) if joints else 0
        e.n_trailers = n
        e.beta_meas_rad = [joints.get(i, math.nan) for i in range(1, n + 1)]
        # Wheel speeds measured by the board are not on the bus; the setpoints are (command_t).
        e.wheel_meas_right_radps = e.wheel_meas_left_radps = math.nan
        e.camera_accepted = int(self._get("telemetry_board", "camera_accepted", -1))
        e.camera_rejected = int(self._get("telemetry_board", "camera_rejected", -1))
        self.lc.publish(self.channels["estimate"], e.encode())

    def _publish_reference(self, host_s):
        r = self.types.reference_t()
        self._stamp(r, host_s)
        ref = self.latest["telemetry_reference"]
        r.theta_Nr_rad, r.x_Nr_m, r.y_Nr_m = float(ref["heading"]), float(ref["x"]), float(ref["y"])
        r.omega_Nr_radps = r.v_Nr_mps = math.nan  # not on the bus
        self.lc.publish(self.channels["reference"], r.encode())

    def _publish_command(self, host_s):
        c = self.types.command_t()
        self._stamp(c, host_s)
        cmd = self.latest["telemetry_command"]
        c.omega_0_radps, c.v_0_mps, c.scale = float(cmd["u0_omega"]), float(cmd["u0_v"]), float(cmd["scale"])
        c.omega_0_raw_radps = c.v_0_raw_mps = math.nan  # the cascade output before scaling is not on the bus
        c.wheel_right_radps = self._get("telemetry_wheels", "wheel_right")
        c.wheel_left_radps = self._get("telemetry_wheels", "wheel_left")
        c.voltage_right_V = c.voltage_left_V = math.nan  # not on the bus
        self.lc.publish(self.channels["command"], c.encode())

    def poll(self, timeout_s=0.01):
        """One round: the heartbeat if due, pending LCM messages, then CAN frames until none is pending."""
        self.heartbeat_due(self.clock())
        self.lc.handle_timeout(0)
        msg = self.bus.recv(timeout_s)
        while msg is not None:
            self.receive(msg)
            msg = self.bus.recv(0)
