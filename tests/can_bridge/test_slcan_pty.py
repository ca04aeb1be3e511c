"""The operator commands over slcan, against a peer on the other end of a pty.

tools/nsnt_can_bridge.py runs as a separate process with `--interface slcan
--channel <pty>` (python-can's slcan interface on the tty). The peer here
speaks the slcan text protocol itself (t<id><dlc><data>\\r), decodes the frame
with cantools straight from the DBC and checks its CRC and counter, then
answers with a heartbeat_dsp it encoded the same way."""
import os
import pty
import subprocess
import sys
import threading
import tty
from pathlib import Path

import cantools
import pytest

from nsnt_can.crc import frame_crc

ROOT = Path(__file__).resolve().parents[2]
DB = cantools.database.load_file(str(ROOT / "hal/can/nsnt.dbc"), strict=True)
STATE = {"disarmed": 1, "armed": 2, "running": 3, "latched": 5}


def slcan_frame(name, values, counter):
    msg = DB.get_message_by_name(name)
    data = bytearray(msg.encode(dict(values, crc=0, counter=counter), strict=True))
    data[0] = frame_crc(msg.frame_id, data)
    return f"t{msg.frame_id:03X}8{data.hex().upper()}\r".encode()


def heartbeat(state, counter=0, corrupt=False, dsp_time_us=4242):
    text = bytearray(slcan_frame("heartbeat_dsp", {"state": STATE[state], "dsp_time_us": dsp_time_us}, counter))
    if corrupt:
        text[5:7] = b"00" if text[5:7] != b"00" else b"11"  # byte 0, the CRC
    return bytes(text)


class Peer:
    """The DSP end of the pty: records the slcan lines, answers the first data
    frame with `replies`, or each data frame k with answer(k)."""

    def __init__(self, master_fd, replies, answer=None):
        self.fd, self.replies, self.answer = master_fd, list(replies), answer
        self.lines, self.frames = [], []
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        buf = b""
        while True:
            try:
                chunk = os.read(self.fd, 256)
            except OSError:
                return  # the other end closed
            if not chunk:
                return
            buf += chunk
            while b"\r" in buf:
                line, buf = buf.split(b"\r", 1)
                self.lines.append(line.decode())
                if line.startswith(b"t"):
                    self.frames.append(line.decode())
                    for reply in self.replies:
                        os.write(self.fd, reply)
                    self.replies = []
                    if self.answer:
                        os.write(self.fd, self.answer(len(self.frames) - 1))


def run_cli(tmp_path, replies, *command, timeout_s="2"):
    master, slave = pty.openpty()
    tty.setraw(slave)
    peer = Peer(master, replies)
    try:
        proc = subprocess.run([sys.executable, str(ROOT / "tools/nsnt_can_bridge.py"), "--interface", "slcan",
                               "--channel", os.ttyname(slave), "--bitrate", "1000000", "--timeout", timeout_s,
                               "--counter-file", str(tmp_path / "counters.json"), *command],
                              capture_output=True, text=True, timeout=60)
    finally:
        os.close(slave)
        os.close(master)
        peer.thread.join(5)
    return proc, peer


def decode(line):
    """(message name, raw signals, counter) of an slcan data line, after the CRC check."""
    frame_id, dlc, data = int(line[1:4], 16), int(line[4]), bytes.fromhex(line[5:])
    assert dlc == 8 and len(data) == 8, line
    msg = DB.get_message_by_frame_id(frame_id)
    assert data[0] == frame_crc(frame_id, data), f"{msg.name}: CRC 0x{data[0]:02X} is not the documented one"
    values = msg.decode(data, decode_choices=False, scaling=True)
    return msg.name, values, values["counter"]


def test_arm_sends_the_frame_and_reports_the_state(tmp_path):
    proc, peer = run_cli(tmp_path, [heartbeat("armed")], "arm")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "DSP state: armed" in proc.stdout
    assert "S8" in peer.lines and "O" in peer.lines, f"slcan set-up (1 Mbit/s, open) missing: {peer.lines}"
    assert len(peer.frames) == 1, peer.frames
    name, values, counter = decode(peer.frames[0])
    assert name == "operator_command" and values["command"] == 1
    assert counter == 0  # a fresh counter file


def test_successive_commands_step_the_counter(tmp_path):
    counters = []
    for command in (["arm"], ["stop"], ["rearm"]):
        state = {"arm": "armed", "stop": "disarmed", "rearm": "disarmed"}[command[0]]
        proc, peer = run_cli(tmp_path, [heartbeat(state)], *command)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        counters.append(decode(peer.frames[0])[2])
    assert counters == [0, 1, 2]


def test_start_and_parameter_write_carry_their_fields(tmp_path):
    # Before its t = 0 the DSP reports armed; the first heartbeat at or after it decides.
    replies = [heartbeat("armed", 0, dsp_time_us=123000000), heartbeat("running", 1, dsp_time_us=123456789)]
    proc, peer = run_cli(tmp_path, replies, "start", "--trajectory", "7", "--at-us", "123456789")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "DSP state: running" in proc.stdout
    name, values, _ = decode(peer.frames[0])
    assert (name, values["command"], values["trajectory_id"], values["start_at_us"]) == \
        ("operator_command", 2, 7, 123456789)

    proc, peer = run_cli(tmp_path, [heartbeat("disarmed")], "set", "3", "-0.25")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    name, values, counter = decode(peer.frames[0])
    assert name == "parameter_write" and values["parameter_id"] == 3
    assert values["value"] == pytest.approx(-0.25, abs=1e-6)
    assert counter == 0  # each message has its own counter


def test_a_start_the_dsp_did_not_take_fails_once_its_time_has_passed(tmp_path):
    replies = [heartbeat("armed", 0, dsp_time_us=1000), heartbeat("armed", 1, dsp_time_us=2000)]
    proc, _ = run_cli(tmp_path, replies, "start", "--trajectory", "0", "--at-us", "1500")
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "expected running" in proc.stderr


def test_a_corrupt_heartbeat_is_ignored_and_another_state_fails(tmp_path):
    proc, _ = run_cli(tmp_path, [heartbeat("armed", corrupt=True), heartbeat("latched", counter=1)], "arm")
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "ignored: heartbeat_dsp: CRC" in proc.stderr
    assert "the DSP reports latched, expected armed" in proc.stderr


def test_no_heartbeat_means_unknown(tmp_path):
    proc, peer = run_cli(tmp_path, [], "estop", timeout_s="0.5")
    assert proc.returncode == 3, proc.stdout + proc.stderr
    assert "no heartbeat_dsp within 0.5 s" in proc.stderr
    assert decode(peer.frames[0])[1]["command"] == 4
