"""nsnt-sim's CAN bus as the lab's tools read it: `--can-log` in candump's log
format, read back by python-can's LogReader and decoded by cantools against
hal/can/nsnt.dbc (both independent of the simulator and the firmware codec).

Every frame of a realistic EA run decodes, carries the CRC of docs/can.md,
and moves its message's counter by one; the counts agree with summary.json;
frames never overlap on the wire; the telemetry carries the estimate that
trace.csv records, and the camera frames the poses the firmware fused. With
corruption injected, exactly the corrupted frames fail the CRC.
"""
import csv
import json
import os
import pathlib
import subprocess
import sys

import can
import cantools
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
from nsnt_can.crc import frame_crc  # noqa: E402

DB = cantools.database.load_file(str(ROOT / "hal/can/nsnt.dbc"), strict=True)
SIM = os.environ.get("NSNT_SIM")
MIN_FRAME_S = 111e-6  # the shortest 8-byte frame at 1 Mbit/s, without stuff bits (docs/can.md)

pytestmark = pytest.mark.skipif(not SIM, reason="NSNT_SIM (the nsnt-sim program) is not set; run through ctest")


def run_sim(tmp_path, scenario_text=None, duration="20"):
    scenario = ROOT / "scenarios/EA.yaml"
    if scenario_text is not None:
        scenario = tmp_path / "s.yaml"
        scenario.write_text(scenario_text)
    out = tmp_path / "out"
    log = tmp_path / "can.log"
    subprocess.run([SIM, str(scenario), "--quiet", "--duration", duration, "--out", str(out), "--can-log", str(log)],
                   check=True)
    summary = json.loads((out / "summary.json").read_text())
    with open(out / "trace.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return list(can.LogReader(str(log))), summary, rows


def test_every_frame_decodes_and_the_counts_match_the_summary(tmp_path):
    frames, summary, _ = run_sim(tmp_path)
    assert frames, "the log is empty"
    counts = {}
    last_counter = {}
    previous_end = 0.0
    for m in frames:
        assert not m.is_extended_id and m.dlc == 8
        msg = DB.get_message_by_frame_id(m.arbitration_id)
        values = msg.decode(m.data, decode_choices=False)
        assert values["crc"] == frame_crc(m.arbitration_id, m.data), f"bad CRC in {m}"
        # Counters move by one per frame of a message (no loss injected here).
        if msg.name in last_counter and msg.name != "camera_pose_time":
            assert values["counter"] == (last_counter[msg.name] + 1) % 16, f"{msg.name} counter jumped"
        last_counter[msg.name] = values["counter"]
        counts[msg.name] = counts.get(msg.name, 0) + 1
        # The stamp is the frame's end: two frames are at least a frame apart.
        assert m.timestamp - previous_end >= MIN_FRAME_S - 1e-9, f"frames overlap at {m.timestamp}"
        previous_end = m.timestamp
    for name, stats in summary["can"]["messages"].items():
        assert counts.get(name, 0) == stats["transmitted"], name
    assert counts["camera_pose"] == counts["camera_pose_time"] == summary["can"]["pc"]["camera_sent"]
    assert summary["can"]["dsp"]["refused"]["crc"] == 0
    assert summary["can"]["pc"]["decoded"] == summary["can"]["pc"]["received"]


def test_the_frames_carry_what_the_trace_records(tmp_path):
    frames, _, rows = run_sim(tmp_path)
    estimates = [DB.decode_message(m.arbitration_id, m.data) for m in frames
                 if m.arbitration_id == DB.get_message_by_name("telemetry_estimate").frame_id]
    assert len(estimates) == len(rows), "one telemetry_estimate per control period"
    for k, (e, row) in enumerate(zip(estimates, rows)):
        assert abs(e["x"] - float(row["x_N_est"])) <= 0.0005 + 1e-6, k  # 1 mm resolution
        assert abs(e["y"] - float(row["y_N_est"])) <= 0.0005 + 1e-6, k
    poses = {(round(d["x"], 3), round(d["y"], 3)) for d in
             (DB.decode_message(m.arbitration_id, m.data) for m in frames
              if m.arbitration_id == DB.get_message_by_name("camera_pose").frame_id)}
    fused = [(round(float(r["camera_x"]), 3), round(float(r["camera_y"]), 3)) for r in rows if int(r["camera"]) > 0]
    assert fused, "no camera frame reached the firmware"
    assert all(p in poses for p in fused), "the trace records a camera pose no frame carried"


def test_exactly_the_corrupted_frames_fail_the_crc(tmp_path):
    text = (ROOT / "scenarios/EA.yaml").read_text() + "\ncan: {corruption_rate: 0.02}\n"
    frames, summary, _ = run_sim(tmp_path, text, duration="10")
    bad = sum(1 for m in frames if m.data[0] != frame_crc(m.arbitration_id, m.data))
    corrupted = sum(s["corrupted"] for s in summary["can"]["messages"].values())
    assert corrupted > 0
    # A flipped CRC byte bit or data bit: CRC-8 SAE J1850 detects every single-bit error.
    assert bad == corrupted
    to_dsp = sum(s["corrupted"] for n, s in summary["can"]["messages"].items() if DB.get_message_by_name(n).senders == ["PC"])
    assert summary["can"]["dsp"]["refused"]["crc"] == to_dsp
    assert summary["can"]["pc"]["refused"]["crc"] == corrupted - to_dsp
