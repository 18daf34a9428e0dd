"""Reads a recorded .lcm log (lcm-logger, or smps-ctl record) of a service's
channels back into messages, whole frames and diagnostics tables."""

from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np

from .channels import DEFAULT_PREFIX, Channels
from .frames import FrameAssembler, ParticleFrame
from .lcm import EventLog
from .messages import Command, DiagnosticsRow, Frame, LogLine, Reply, Status

_DECODERS = {
    "command": Command,
    "reply": Reply,
    "status": Status,
    "diag": DiagnosticsRow,
    "log": LogLine,
}


@dataclass
class Recording:
    path: str
    frames: List[ParticleFrame] = field(default_factory=list)
    diagnostics: List[DiagnosticsRow] = field(default_factory=list)
    statuses: List[Status] = field(default_factory=list)
    commands: List[Command] = field(default_factory=list)
    replies: List[Reply] = field(default_factory=list)
    logs: List[LogLine] = field(default_factory=list)
    frames_lost: int = 0    # frames missing a chunk
    undecodable: int = 0    # events on the service's channels that did not parse
    other_events: int = 0   # events on other channels

    def run_ids(self) -> List[str]:
        seen: Dict[str, None] = {}
        for row in self.diagnostics:
            seen.setdefault(row.run_id)
        for frame in self.frames:
            seen.setdefault(frame.run_id)
        return [r for r in seen if r]

    def diagnostics_table(self, run_id: Optional[str] = None) -> Dict[str, np.ndarray]:
        """Columns of the run's diagnostics (the first run when not named),
        in time order, one value per output, as diagnostics.csv has them."""
        if run_id is None:
            ids = self.run_ids()
            run_id = ids[0] if ids else ""
        rows = sorted((r for r in self.diagnostics if r.run_id == run_id), key=lambda r: r.frame)
        if not rows:
            return {}
        names = list(rows[0].names)
        unique = {}
        for row in rows:
            unique[row.frame] = row  # a row received twice counts once
        values = np.array([list(r.values) for r in unique.values()], dtype=np.float64)
        return {name: values[:, i] for i, name in enumerate(names)}

    def frames_of(self, run_id: str) -> List[ParticleFrame]:
        return [f for f in self.frames if f.run_id == run_id]


def read_log(path: str, prefix: str = DEFAULT_PREFIX) -> Recording:
    channels = Channels.for_prefix(prefix)
    recording = Recording(path)
    assembler = FrameAssembler()
    lists = {
        "command": recording.commands,
        "reply": recording.replies,
        "status": recording.statuses,
        "diag": recording.diagnostics,
        "log": recording.logs,
    }
    with EventLog(path, "r") as log:
        for event in log:
            kind = channels.kind_of(event.channel)
            if not kind:
                recording.other_events += 1
                continue
            try:
                if kind == "frame":
                    chunk = Frame()
                    chunk.ParseFromString(event.data)
                    frame = assembler.add(chunk)
                    if frame is not None:
                        recording.frames.append(frame)
                    continue
                message = _DECODERS[kind]()
                message.ParseFromString(event.data)
                lists[kind].append(message)
            except Exception:  # noqa: BLE001 - a log may hold anything; count it
                recording.undecodable += 1
    recording.frames_lost = assembler.lost
    return recording
