"""Reading batch and comparison folders (``octamp run`` / ``octamp compare`` output) into Python.

Tables come as lists of dicts, one per row, with numbers as int or float and empty cells as
None; ``.frame(name)`` gives a table as a pandas DataFrame where pandas is installed (it is
never required).
"""

from __future__ import annotations

import csv
import json
import os
from pathlib import Path
from typing import Dict, List, Optional, Union

from .errors import BadInput

Row = Dict[str, object]


def _value(text: str) -> object:
    if text == "":
        return None
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def read_table(path: Union[str, os.PathLike]) -> List[Row]:
    """A CSV table of octamp's as a list of dicts."""
    path = Path(path)
    try:
        with path.open(newline="") as f:
            reader = csv.DictReader(f)
            rows = []
            for line, row in enumerate(reader, start=2):
                if None in row:
                    raise BadInput(f"{path}:{line}: more cells than the header has columns", 31)
                rows.append({k: _value(v if v is not None else "") for k, v in row.items()})
            return rows
    except FileNotFoundError:
        raise BadInput(f"{path}: no such table", 31) from None
    except (UnicodeDecodeError, csv.Error) as e:
        raise BadInput(f"{path}: not a CSV table: {e}", 31) from None


def _json(path: Path) -> Optional[dict]:
    if not path.exists():
        return None
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise BadInput(f"{path}:{e.lineno}: not JSON: {e.msg}", 31) from None


class _Tables:
    def frame(self, name: str):
        """Table ``name`` as a pandas DataFrame (pandas must be installed)."""
        try:
            import pandas
        except ImportError:
            raise ImportError("octamp: .frame() needs pandas (Debian python3-pandas); the tables are lists of dicts "
                              "without it") from None
        return pandas.DataFrame(getattr(self, name))


class Batch(_Tables):
    """A batch folder: ``config`` (batch.json), ``summary`` (summary.json, None for an unfinished
    batch), ``problems``, ``actions`` and ``plans`` (the merged tables)."""

    def __init__(self, folder: Union[str, os.PathLike]):
        self.folder = Path(folder)
        config = _json(self.folder / "batch.json")
        if config is None:
            raise BadInput(f"{self.folder}: not a batch folder (no batch.json)", 31)
        self.config: dict = config
        self.summary: Optional[dict] = _json(self.folder / "summary.json")
        if not (self.folder / "problems.csv").exists():
            raise BadInput(f"{self.folder}: the batch has not finished (no merged problems.csv); `octamp run --resume` "
                           "ends it", 31)
        self.problems = read_table(self.folder / "problems.csv")
        self.actions = read_table(self.folder / "actions.csv")
        self.plans = read_table(self.folder / "plans.csv")

    @property
    def mode(self) -> str:
        return self.config.get("mode", "")

    @property
    def task(self) -> str:
        return self.config.get("task", "")

    def __repr__(self) -> str:
        return f"Batch({str(self.folder)!r}: {self.task} {self.mode}, {len(self.problems)} problems)"


class Comparison(_Tables):
    """A comparison folder: ``batches`` by their folder's name (the keying: ``sa``, ``ac``, …; with
    the paper's loop beside octamp's, ``sa-paper-loop`` …), ``table3`` and ``causes``."""

    def __init__(self, folder: Union[str, os.PathLike]):
        self.folder = Path(folder)
        self.batches: Dict[str, Batch] = {}
        for sub in sorted(p for p in self.folder.iterdir() if (p / "batch.json").exists()):
            b = Batch(sub)
            self.batches[sub.name] = b
        if not self.batches:
            raise BadInput(f"{self.folder}: neither a batch folder nor a comparison folder (no batch.json in it or "
                           "its subfolders)", 31)
        self.table3 = read_table(self.folder / "table3.csv") if (self.folder / "table3.csv").exists() else []
        self.causes = read_table(self.folder / "causes.csv") if (self.folder / "causes.csv").exists() else []

    def __getitem__(self, mode: str) -> Batch:
        return self.batches[mode]

    def __repr__(self) -> str:
        return f"Comparison({str(self.folder)!r}: {', '.join(self.batches)})"


def load_batch(folder: Union[str, os.PathLike]) -> Union[Batch, Comparison]:
    """Reads a batch folder (``octamp run``) as a :class:`Batch`, or a comparison folder
    (``octamp compare``, ``octamp disturb``) as a :class:`Comparison` of its batches."""
    folder = Path(folder)
    if not folder.is_dir():
        raise BadInput(f"{folder}: no such folder", 31)
    if (folder / "batch.json").exists():
        return Batch(folder)
    return Comparison(folder)
