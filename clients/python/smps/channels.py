"""Channel names: one LCM channel per message kind, behind a prefix."""

from typing import NamedTuple

DEFAULT_PREFIX = "SMPS"


class Channels(NamedTuple):
    command: str
    reply: str
    status: str
    frame: str
    diag: str
    log: str

    @classmethod
    def for_prefix(cls, prefix: str = DEFAULT_PREFIX) -> "Channels":
        return cls(*(f"{prefix}_{kind}" for kind in ("COMMAND", "REPLY", "STATUS", "FRAME", "DIAG", "LOG")))

    def kind_of(self, channel: str) -> str:
        """'command', 'reply', ... for one of these channels, else ''."""
        for kind, name in self._asdict().items():
            if name == channel:
                return kind
        return ""
