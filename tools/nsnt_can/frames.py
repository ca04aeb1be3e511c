"""Frames of hal/can/nsnt.dbc encoded and decoded by cantools, with the CRC in
byte 0 and the 4-bit counter (docs/can.md, "CRC and counter")."""
import json
import os
from pathlib import Path

import cantools

from .crc import frame_crc

DBC_PATH = Path(__file__).resolve().parents[2] / "hal/can/nsnt.dbc"
COUNTER_MODULO = 16


class FrameError(ValueError):
    """A received frame that fails a check; the message says which."""


class Codec:
    def __init__(self, dbc_path=DBC_PATH):
        self.db = cantools.database.load_file(str(dbc_path), strict=True)

    def message(self, name):
        try:
            return self.db.get_message_by_name(name)
        except KeyError:
            raise ValueError(f"no message '{name}' in the DBC") from None

    def ids(self, sender=None):
        """Frame identifiers of the DBC, of one sender ('PC' or 'DSP') if given."""
        return sorted(m.frame_id for m in self.db.messages if sender is None or sender in m.senders)

    def encode(self, name, signals, counter):
        """The 8 data bytes of `name` with `signals` (physical values), the counter and the CRC.
        A value outside the DBC's range raises naming the signal."""
        msg = self.message(name)
        values = dict(signals, crc=0, counter=counter % COUNTER_MODULO)
        try:
            data = bytearray(msg.encode(values, strict=True))
        except Exception as err:  # cantools raises several types; keep its text, add the message
            raise ValueError(f"{name}: {err}") from None
        data[0] = frame_crc(msg.frame_id, data)
        return bytes(data)

    def decode(self, frame_id, data, is_extended=False):
        """(message name, physical signals) of a received frame, after the format and CRC checks."""
        if is_extended:
            raise FrameError(f"frame 0x{frame_id:X}: extended identifier (the link uses 11-bit ones)")
        try:
            msg = self.db.get_message_by_frame_id(frame_id)
        except KeyError:
            raise FrameError(f"frame 0x{frame_id:03X}: identifier not in the DBC") from None
        if len(data) != 8:
            raise FrameError(f"{msg.name}: DLC {len(data)}, expected 8")
        if data[0] != frame_crc(frame_id, data):
            raise FrameError(f"{msg.name}: CRC 0x{data[0]:02X}, expected 0x{frame_crc(frame_id, data):02X}")
        try:
            values = msg.decode(bytes(data), decode_choices=False)
        except Exception as err:  # an unknown multiplexer group, among others
            raise FrameError(f"{msg.name}: {err}") from None
        for sig in msg.signals:
            v = values.get(sig.name)
            if v is None:
                continue
            # Half a step of slack: the DBC's bounds are rounded physical values.
            slack = abs(sig.scale) / 2
            if (sig.minimum is not None and v < sig.minimum - slack) or \
                    (sig.maximum is not None and v > sig.maximum + slack):
                raise FrameError(f"{msg.name}: {sig.name} = {v} outside [{sig.minimum}, {sig.maximum}]")
        return msg.name, values


# A receiver accepts a counter 1..COUNTER_WINDOW ahead of the last accepted one.
COUNTER_WINDOW = 3


class ReceiveCounters:
    """The counter rule on reception (docs/can.md): per message, the first frame
    sets the state, then a counter 1..3 ahead is accepted; a repeat (replay) or
    any other step (stale) is refused. The state moves only on an accepted frame,
    with one exception for the DSP's periodic messages: after a stale frame, the
    next one whose counter follows it re-syncs (more frames lost than the window
    takes would otherwise lock the message out for a whole counter cycle)."""

    def __init__(self):
        self._last = {}
        self._resync = {}

    def check(self, name, counter):
        last = self._last.get(name)
        if last is not None:
            step = (counter - last) % COUNTER_MODULO
            if step == 0:
                raise FrameError(f"{name}: counter {counter} repeated (replayed frame)")
            if step > COUNTER_WINDOW:
                candidate = self._resync.get(name)
                if candidate is None or counter != (candidate + 1) % COUNTER_MODULO:
                    self._resync[name] = counter
                    raise FrameError(f"{name}: counter {counter} after {last}: stale or more than "
                                     f"{COUNTER_WINDOW - 1} frames lost")
        self._last[name] = counter
        self._resync.pop(name, None)


class Counters:
    """The next counter of each message sent, optionally kept in a JSON file so
    that successive operator commands step the counter as the DSP's window
    expects (docs/can.md: 1..3 ahead of the last accepted one)."""

    def __init__(self, path=None):
        self._path = Path(path) if path else None
        self._next = {}
        if self._path and self._path.exists():
            try:
                loaded = json.loads(self._path.read_text())
                self._next = {str(k): int(v) % COUNTER_MODULO for k, v in loaded.items()}
            except (ValueError, AttributeError) as err:
                raise ValueError(f"counter file {self._path}: {err}") from None

    def take(self, name):
        value = self._next.get(name, 0)
        self._next[name] = (value + 1) % COUNTER_MODULO
        if self._path:
            self._path.parent.mkdir(parents=True, exist_ok=True)
            tmp = self._path.with_suffix(".tmp")
            tmp.write_text(json.dumps(self._next, sort_keys=True))
            os.replace(tmp, self._path)
        return value
