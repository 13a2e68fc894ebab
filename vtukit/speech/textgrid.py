"""Praat TextGrid files with interval tiers: write the long text format, read what tools write.

Reading follows Praat's own text reader: a file is a stream of values (numbers, "strings",
<flags>); in the long format the words around them ("xmin =", "intervals [3]:") are labels and
are skipped. So the long and short formats read alike, in UTF-8 (with or without BOM), UTF-16
LE/BE or Latin-1, with LF, CRLF or CR line ends. Point tiers (TextTier) are parsed and dropped.

Interval tiers come back tiling their domain, as Praat keeps them: the gaps that ELAN and praatio
(includeBlankSpaces=False) leave before, between and after intervals read as empty-label
intervals (silence). A tier without intervals reads as []. What is really broken is refused with
file:line: intervals overlapping or out of time order, outside the tier's domain, unreadable or
truncated files. The writer is stricter: it writes only tiers that already tile the domain.
"""

from __future__ import annotations

import codecs
import math
import os
import re
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from decimal import Decimal
from pathlib import Path
from typing import NamedTuple

from vtukit.core.fsutil import current_umask

TOLERANCE = 1e-9  # seconds; intervals this close meet (no gap, no overlap)
_END = r"(?![^\s\"\[])"  # a value ends at white space, a quote or a bracket
_WORDS = r"[A-Za-z]++[?:]?+(?:[^\S\n]++[A-Za-z]++[?:]?+)*"  # "xmin", "intervals: size", "tiers?"
# One piece of the text after optional blanks; the labels Praat's long format puts around the
# values ("xmin =", "intervals: size =", "tiers?") are one piece each and are skipped.
_PIECE = re.compile(
    r"[^\S\n]*(?:(?P<newline>\n)"
    # Strings may span lines; "" is a quote. Quantifiers are possessive (*+, ++): an unclosed
    # string or a bad value fails at once instead of backtracking through every way to split it.
    r'|(?P<string>"(?:[^"]++|"")*+")'
    rf"|(?P<number>[-+]?(?:\d++(?:\.\d*+)?+|\.\d++)(?:[eE][-+]?\d++)?+){_END}"
    rf"|(?P<flag><exists>|<absent>){_END}"
    rf"|(?P<label>(?:{_WORDS})?[^\S\n]*=|(?:{_WORDS}|:){_END})"
    r"|(?P<comment>![^\n]*)"  # short format, to the end of the line
    r"|(?P<index>\[[^\]\n]*\])"  # "item [2]:", "intervals [5]:", "item []:"
    r'|(?P<word>[^\s"\[]+)|(?P<end>\Z)|(?P<other>.))',
    re.DOTALL,
)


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
    # Where things are in the file read, for error messages (empty when built in code): per tier,
    # the line of each interval's label (a filled gap: of the interval after it, or the last one)
    # and the line where the tier starts.
    lines: dict[str, list[int]] = field(default_factory=dict, compare=False)
    tier_lines: dict[str, int] = field(default_factory=dict, compare=False)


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
    # The shortest digits that read back to the same float, never in exponent form (praatio
    # and other regex-based readers do not read "5e-05").
    text = format(Decimal(repr(value + 0.0)), "f")  # + 0.0: -0.0 is written "0"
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
    """The file's text with "\n" line ends, whatever encoding and line ends it was written in."""
    return _to_text(data).replace("\r\n", "\n").replace("\r", "\n")


def _to_text(data: bytes) -> str:
    if data.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        return data.decode("utf-16")
    if data[:2] in (b"\x00F", b"F\x00"):  # 'F' of "File type" in UTF-16 without a BOM
        return data.decode("utf-16-be" if data[0] == 0 else "utf-16-le")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")  # older Praat wrote ISO 8859-1


def _tokens(text: str, path: Path) -> list[_Token]:
    tokens: list[_Token] = []
    line, after_equals = 1, False
    for match in _PIECE.finditer(text):
        kind = match.lastgroup
        if kind == "newline":
            if after_equals:
                raise TextGridError(f"{path}:{line}: missing value after '='")
            line += 1
        elif kind in ("number", "flag"):
            tokens.append(_Token(kind, match.group(kind), line))
            after_equals = False
        elif kind == "string":
            piece = match.group(kind)
            tokens.append(_Token(kind, piece[1:-1].replace('""', '"'), line))
            line += piece.count("\n")
            after_equals = False
        elif kind == "label" and not after_equals:
            after_equals = match.group(kind).endswith("=")
        elif kind in ("label", "word"):
            word = match.group(kind).split()[0]
            raise TextGridError(
                f"{path}:{line}: unreadable value {word!r}{_unclosed_hint(tokens, line)}"
            )
        elif kind == "other":
            problem = "unterminated string" if match.group(kind) == '"' else "unclosed '['"
            raise TextGridError(f"{path}:{line}: {problem}")
    if after_equals:
        raise TextGridError(f"{path}:{line}: missing value after '='")
    return tokens


def _unclosed_hint(tokens: list[_Token], line: int) -> str:
    """Strings may span lines, so a missing closing quote shows up later; say where it may be."""
    if tokens and tokens[-1].kind == "string" and tokens[-1].line < line:
        return f" (is the string opened on line {tokens[-1].line} unclosed?)"
    return ""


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
        return float(self.next("number", what)) + 0.0  # + 0.0: "-0" reads as 0.0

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
    grid = TextGrid(xmin, xmax, {})
    for _ in range(reader.count("size") if exists else 0):
        _read_tier(reader, grid)
    if reader.pos < len(reader.tokens):
        raise reader.error("unexpected content after the last tier")
    return grid


def read_textgrid(path: str | Path) -> dict[str, list[Interval]]:
    """Interval tiers of a TextGrid file: tier name -> [Interval(start, end, label)]."""
    return load_textgrid(path).tiers


def _read_tier(reader: _Reader, grid: TextGrid) -> None:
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
    if name in grid.tiers:
        raise TextGridError(f"{reader.path}:{tier_line}: duplicate interval tier {name!r}")
    intervals, time_lines, label_lines = [], [], []
    for _ in range(size):
        start_line, start = reader.line, reader.number("interval xmin")
        end_line, end = reader.line, reader.number("interval xmax")
        time_lines.append((start_line, end_line))
        label_lines.append(reader.line)
        intervals.append(Interval(start, end, reader.string("interval text")))
    problem = _read_problem(name, intervals, time_lines, xmin, xmax)
    if problem:
        raise TextGridError(f"{reader.path}:{problem[0]}: {problem[1]}")
    grid.tiers[name], grid.lines[name] = _fill_gaps(intervals, label_lines, xmin, xmax)
    grid.tier_lines[name] = tier_line


def _read_problem(
    name: str,
    intervals: Sequence[Interval],
    lines: Sequence[tuple[int, int]],
    xmin: float,
    xmax: float,
) -> tuple[int, str] | None:
    """(line, message) of the first time that no tool writes on purpose, or None; `lines` holds
    the lines of each interval's xmin and xmax.

    Gaps are allowed (they are silence); overlaps, reversed intervals and times outside the
    tier's domain are not."""
    where = f"tier {name!r} interval"
    for k, (start, end, _) in enumerate(intervals):
        if not end > start:
            return lines[k][0], f"{where} {k + 1} ends at {end}, not after its start {start}"
        before = intervals[k - 1] if k else None
        if before and start < before.start:
            return lines[k][0], (
                f"{where} {k + 1} starts at {start}, before interval {k} starts at "
                f"{before.start} (intervals must be in time order)"
            )
        if before and start < before.end - TOLERANCE:
            return lines[k][0], (
                f"{where} {k + 1} starts at {start} but interval {k} ends at {before.end} "
                "(intervals overlap)"
            )
    if intervals and intervals[0].start < xmin - TOLERANCE:
        start = intervals[0].start
        return lines[0][0], f"{where} 1 starts at {start}, before the tier's xmin {xmin}"
    if intervals and intervals[-1].end > xmax + TOLERANCE:
        end, last = intervals[-1].end, len(intervals)
        return lines[-1][1], f"{where} {last} ends at {end}, after the tier's xmax {xmax}"
    return None


def _fill_gaps(
    intervals: Sequence[Interval], lines: Sequence[int], xmin: float, xmax: float
) -> tuple[list[Interval], list[int]]:
    """The intervals with each gap (before, between, after them) as an empty-label interval."""
    if not intervals:
        return [], []
    filled: list[Interval] = []
    filled_lines: list[int] = []
    previous_end = xmin
    for interval, line in zip(intervals, lines, strict=True):
        if interval.start > previous_end + TOLERANCE:
            filled.append(Interval(previous_end, interval.start, ""))
            filled_lines.append(line)
        filled.append(interval)
        filled_lines.append(line)
        previous_end = interval.end
    if xmax > previous_end + TOLERANCE:
        filled.append(Interval(previous_end, xmax, ""))
        filled_lines.append(lines[-1])
    return filled, filled_lines
