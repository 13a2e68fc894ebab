"""Praat TextGrid files with interval tiers: write the long text format, read long or short.

Reading follows Praat's own text reader: a file is a stream of values (numbers, "strings",
<flags>); in the long format the words around them ("xmin =", "intervals [3]:") are labels and
are skipped. Point tiers (TextTier) are parsed and dropped: only interval tiers are returned.
"""

from __future__ import annotations

import codecs
import math
import os
import re
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

from vtukit.core.fsutil import current_umask

TOLERANCE = 1e-9  # seconds; adjacent intervals must meet within this
_NUMBER = re.compile(r"^[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?$")
_LABEL = re.compile(r"^(?:[A-Za-z]+[?:]?|=|:)$")
_FLAGS = ("<exists>", "<absent>")


class TextGridError(ValueError):
    """A malformed TextGrid; the message names the file and, when reading, the line."""


class Interval(NamedTuple):
    start: float
    end: float
    label: str


@dataclass(frozen=True)
class TextGrid:
    xmin: float
    xmax: float
    tiers: dict[str, list[Interval]]


# ---------------------------------------------------------------- writing


def format_textgrid(
    tiers: Mapping[str, Sequence[tuple[float, float, str]]], xmin: float, xmax: float
) -> str:
    """The long-format text Praat writes for these interval tiers (validated first)."""
    for name, intervals in tiers.items():
        problem = _tier_problem(name, [(a, b) for a, b, _ in intervals], xmin, xmax)
        if problem:
            raise TextGridError(problem[1])
    lines = [
        'File type = "ooTextFile"',
        'Object class = "TextGrid"',
        "",
        f"xmin = {_number(xmin)} ",
        f"xmax = {_number(xmax)} ",
        "tiers? <exists> ",
        f"size = {len(tiers)} ",
        "item []: ",
    ]
    for k, (name, intervals) in enumerate(tiers.items(), start=1):
        lines += [
            f"    item [{k}]:",
            '        class = "IntervalTier" ',
            f"        name = {_string(name)} ",
            f"        xmin = {_number(xmin)} ",
            f"        xmax = {_number(xmax)} ",
            f"        intervals: size = {len(intervals)} ",
        ]
        for j, (start, end, label) in enumerate(intervals, start=1):
            lines += [
                f"        intervals [{j}]:",
                f"            xmin = {_number(start)} ",
                f"            xmax = {_number(end)} ",
                f"            text = {_string(label)} ",
            ]
    return "\n".join(lines) + "\n"


def write_textgrid(
    path: str | Path,
    tiers: Mapping[str, Sequence[tuple[float, float, str]]],
    xmin: float,
    xmax: float,
) -> None:
    """Write interval tiers as a long-format TextGrid (UTF-8), atomically."""
    path = Path(path)
    try:
        text = format_textgrid(tiers, xmin, xmax)
    except TextGridError as exc:
        raise TextGridError(f"{path}: {exc}") from None
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.fchmod(fd, 0o666 & ~current_umask())  # mkstemp's 0600 would ignore the umask
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as handle:
            handle.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _number(value: float) -> str:
    value = float(value)
    if not math.isfinite(value):
        raise TextGridError(f"time {value!r} is not finite")
    text = repr(value)  # shortest text that reads back to the same float
    return text[:-2] if text.endswith(".0") else text


def _string(text: str) -> str:
    return '"' + text.replace('"', '""') + '"'


def _tier_problem(
    name: str, spans: Sequence[tuple[float, float]], xmin: float, xmax: float
) -> tuple[int, str] | None:
    """(index of the offending interval, message) or None if the tier tiles [xmin, xmax]."""
    where = f"tier {name!r}"
    if not spans:
        return 0, f"{where} has no intervals"
    if abs(spans[0][0] - xmin) > TOLERANCE:
        return 0, f"{where} interval 1 starts at {spans[0][0]}, not at the tier's xmin {xmin}"
    for k, (start, end) in enumerate(spans):
        if not end > start:
            return k, f"{where} interval {k + 1} ends at {end}, not after its start {start}"
        if k and abs(start - spans[k - 1][1]) > TOLERANCE:
            return k, (
                f"{where} interval {k + 1} starts at {start} but interval {k} ends at "
                f"{spans[k - 1][1]} (intervals must be ordered and contiguous)"
            )
    if abs(spans[-1][1] - xmax) > TOLERANCE:
        return len(spans) - 1, f"{where} last interval ends at {spans[-1][1]}, not at xmax {xmax}"
    return None


# ---------------------------------------------------------------- reading


class _Token(NamedTuple):
    kind: str  # "number" | "string" | "flag"
    value: str
    line: int


def _decode(data: bytes) -> str:
    if data.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        return data.decode("utf-16")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")  # older Praat wrote ISO 8859-1


def _tokens(text: str, path: Path) -> list[_Token]:
    tokens: list[_Token] = []
    pos, line, after_equals = 0, 1, False
    while pos < len(text):
        char = text[pos]
        if char == "\n":
            if after_equals:
                raise TextGridError(f"{path}:{line}: missing value after '='")
            line, pos = line + 1, pos + 1
        elif char.isspace():
            pos += 1
        elif char == '"':
            end = _string_end(text, pos, path, line)
            tokens.append(_Token("string", text[pos + 1 : end].replace('""', '"'), line))
            line += text.count("\n", pos, end)
            pos, after_equals = end + 1, False
        elif char == "!":  # comment (short format), to the end of the line
            pos = _line_end(text, pos)
        elif char == "[":  # "item [2]:", "intervals [5]:", "item []:"
            close = text.find("]", pos, _line_end(text, pos))
            if close < 0:
                raise TextGridError(f"{path}:{line}: unclosed '['")
            pos = close + 1
        else:
            end = pos
            while end < len(text) and not text[end].isspace() and text[end] not in '"[':
                end += 1
            word, pos = text[pos:end], end
            kind = "number" if _NUMBER.match(word) else "flag" if word in _FLAGS else None
            if kind:
                tokens.append(_Token(kind, word, line))
                after_equals = False
            elif _LABEL.match(word) and not after_equals:
                after_equals = word == "="
            else:
                raise TextGridError(
                    f"{path}:{line}: unreadable value {word!r}{_unclosed_hint(tokens, line)}"
                )
    if after_equals:
        raise TextGridError(f"{path}:{line}: missing value after '='")
    return tokens


def _unclosed_hint(tokens: list[_Token], line: int) -> str:
    """Strings may span lines, so a missing closing quote shows up later; say where it may be."""
    if tokens and tokens[-1].kind == "string" and tokens[-1].line < line:
        return f" (is the string opened on line {tokens[-1].line} unclosed?)"
    return ""


def _line_end(text: str, pos: int) -> int:
    end = text.find("\n", pos)
    return len(text) if end < 0 else end


def _string_end(text: str, start: int, path: Path, line: int) -> int:
    pos = start + 1
    while True:
        end = text.find('"', pos)
        if end < 0:
            raise TextGridError(f"{path}:{line}: unterminated string")
        if not text.startswith('""', end):
            return end
        pos = end + 2


class _Reader:
    def __init__(self, tokens: list[_Token], path: Path) -> None:
        self.tokens, self.path, self.pos = tokens, path, 0

    @property
    def line(self) -> int:
        if self.pos < len(self.tokens):
            return self.tokens[self.pos].line
        return self.tokens[-1].line if self.tokens else 1

    def error(self, message: str) -> TextGridError:
        return TextGridError(f"{self.path}:{self.line}: {message}")

    def next(self, kind: str, what: str) -> str:
        if self.pos >= len(self.tokens):
            raise self.error(f"unexpected end of file, expected {what}")
        token = self.tokens[self.pos]
        if token.kind != kind:
            raise self.error(f"expected {what}, found {token.kind} {token.value!r}")
        self.pos += 1
        return token.value

    def number(self, what: str) -> float:
        return float(self.next("number", what))

    def count(self, what: str) -> int:
        line, value = self.line, self.number(what)
        if value < 0 or value != int(value):
            raise TextGridError(f"{self.path}:{line}: {what} must be a whole number, not {value}")
        return int(value)

    def string(self, what: str) -> str:
        return self.next("string", what)


def load_textgrid(path: str | Path) -> TextGrid:
    """Read a TextGrid (long or short text format) with its domain and interval tiers."""
    path = Path(path)
    reader = _Reader(_tokens(_decode(path.read_bytes()), path), path)
    line = reader.line
    if not reader.string("File type").startswith("ooTextFile"):  # old short: "ooTextFile short"
        raise TextGridError(f"{path}:{line}: not a Praat text file (File type is not ooTextFile)")
    line = reader.line
    if reader.string("Object class") != "TextGrid":
        raise TextGridError(f"{path}:{line}: not a TextGrid (Object class is not TextGrid)")
    xmin, xmax = reader.number("xmin"), reader.number("xmax")
    exists = reader.next("flag", "tiers? <exists>") == "<exists>"
    tiers: dict[str, list[Interval]] = {}
    for _ in range(reader.count("size") if exists else 0):
        _read_tier(reader, tiers)
    if reader.pos < len(reader.tokens):
        raise reader.error("unexpected content after the last tier")
    return TextGrid(xmin, xmax, tiers)


def read_textgrid(path: str | Path) -> dict[str, list[Interval]]:
    """Interval tiers of a TextGrid file: tier name -> [Interval(start, end, label)]."""
    return load_textgrid(path).tiers


def _read_tier(reader: _Reader, tiers: dict[str, list[Interval]]) -> None:
    tier_line = reader.line
    kind = reader.string("tier class")
    if kind not in ("IntervalTier", "TextTier"):
        raise TextGridError(f"{reader.path}:{tier_line}: unknown tier class {kind!r}")
    name = reader.string("tier name")
    xmin, xmax = reader.number("tier xmin"), reader.number("tier xmax")
    size = reader.count("number of intervals or points")
    if kind == "TextTier":
        for _ in range(size):
            reader.number("point time")
            reader.string("point mark")
        return
    if name in tiers:
        raise TextGridError(f"{reader.path}:{tier_line}: duplicate interval tier {name!r}")
    intervals, lines = [], []
    for _ in range(size):
        lines.append(reader.line)
        start, end = reader.number("interval xmin"), reader.number("interval xmax")
        intervals.append(Interval(start, end, reader.string("interval text")))
    problem = _tier_problem(name, [(i.start, i.end) for i in intervals], xmin, xmax)
    if problem:
        line = lines[problem[0]] if lines else tier_line
        raise TextGridError(f"{reader.path}:{line}: {problem[1]}")
    tiers[name] = intervals
