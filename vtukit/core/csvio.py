"""The project's one CSV dialect: the csv module, comma separated, "\\n" line ends, minimal
quoting, a header row first. Every CSV the pipeline or the simulator writes goes through here."""

from __future__ import annotations

import csv
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any, TextIO

from vtukit.core.fsutil import atomic_file


def writer(handle: TextIO) -> Any:
    """A csv.writer in the project's dialect."""
    return csv.writer(handle, lineterminator="\n")


def write_csv(path: str | Path, header: Sequence[str], rows: Iterable[Sequence[Any]]) -> None:
    """Write a whole CSV file atomically (header, then the rows)."""
    with atomic_file(path) as handle:
        out = writer(handle)
        out.writerow(header)
        out.writerows(rows)


def read_csv(path: str | Path) -> tuple[list[str], list[list[str]]]:
    """(header, rows) of a CSV file; an empty file gives an empty header."""
    with Path(path).open(newline="") as handle:
        table = list(csv.reader(handle))
    return (table[0], table[1:]) if table else ([], [])
