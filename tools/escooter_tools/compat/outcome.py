"""What one master made of one ride, and the JSON it travels in between processes."""

from __future__ import annotations

import json
import re
from dataclasses import asdict, dataclass, field


@dataclass
class Outcome:
    finished: bool
    values: dict[str, float] = field(default_factory=dict)
    """The ISO results (or other named numbers) at the end of the ride."""
    message: str = ""
    """Why the ride did not finish (or a tool's own summary)."""
    reached: float | None = None
    """The time the ride reached when it stopped early."""
    wall: float = 0.0
    """Wall seconds of the run, loading the FMU included."""

    def to_json(self) -> str:
        return json.dumps(asdict(self))

    @staticmethod
    def from_json(text: str) -> Outcome:
        data = json.loads(text)
        return Outcome(bool(data["finished"]), {k: float(v) for k, v in data["values"].items()},
                       str(data["message"]), data.get("reached"), float(data.get("wall", 0.0)))


def failed(message: str, reached: float | None = None, wall: float = 0.0) -> Outcome:
    return Outcome(False, {}, short(message), reached, wall)


PATH = re.compile(r"(?<![\w.])~?(?:/[\w.+-]+)+/([\w.+-]+)")
"""An absolute path: only its last part is kept (no machine's paths in the table)."""


def short(text: str, limit: int = 160) -> str:
    """One line without file paths, at most `limit` characters (a table cell)."""
    line = PATH.sub(r"\1", " ".join(text.split())).replace("|", "/")
    return line if len(line) <= limit else line[: limit - 1] + "…"
