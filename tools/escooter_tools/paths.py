"""Where the repository and its built FMU are (this package lives in tools/escooter_tools)."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "escooter.fmu"
OUT = ROOT / "out"
