"""The bridge's counter rule on reception (tools/nsnt_can/frames.py,
ReceiveCounters), the same rule as the firmware codec's (docs/can.md, "CRC
and counter"): a window of 1..3, repeats and jumps refused, and a periodic
message re-synced by two frames in sequence after more losses than the
window takes."""
import pytest

from nsnt_can.frames import FrameError, ReceiveCounters


def test_steps_in_the_window_are_taken_across_the_wrap():
    rc = ReceiveCounters()
    counter = 13
    rc.check("telemetry_status", counter)
    for step in (1, 2, 3, 1, 3, 2):
        counter = (counter + step) % 16
        rc.check("telemetry_status", counter)


def test_a_repeat_is_refused_and_does_not_move_the_state():
    rc = ReceiveCounters()
    rc.check("telemetry_status", 4)
    with pytest.raises(FrameError, match="repeated"):
        rc.check("telemetry_status", 4)
    rc.check("telemetry_status", 5)


def test_two_frames_in_sequence_re_sync_after_a_long_loss():
    rc = ReceiveCounters()
    rc.check("heartbeat_dsp", 15)
    with pytest.raises(FrameError, match="stale"):
        rc.check("heartbeat_dsp", 3)  # three lost: one beyond the window
    with pytest.raises(FrameError, match="stale"):
        rc.check("heartbeat_dsp", 9)  # does not follow 3
    rc.check("heartbeat_dsp", 10)  # follows 9: re-synced
    rc.check("heartbeat_dsp", 11)
    with pytest.raises(FrameError, match="repeated"):
        rc.check("heartbeat_dsp", 11)


def test_messages_keep_their_own_state():
    rc = ReceiveCounters()
    rc.check("telemetry_status", 1)
    rc.check("telemetry_error", 9)
    rc.check("telemetry_status", 2)
    rc.check("telemetry_error", 10)
