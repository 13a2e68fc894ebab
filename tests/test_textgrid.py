from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
from praatio import textgrid as praatio_textgrid

from vtukit.speech.textgrid import (
    Interval,
    TextGridError,
    format_textgrid,
    load_textgrid,
    read_textgrid,
    write_textgrid,
)

TIERS = {
    "phones": [
        (0.0, 0.12, ""),
        (0.12, 0.3, "B"),
        (0.3, 1 / 3, "AE1"),
        (1 / 3, 0.1 + 0.45, "K"),
        (0.1 + 0.45, 0.75, "sil"),
    ],
    "words": [(0.0, 0.12, ""), (0.12, 0.55, 'say "back"\nnow é'), (0.55, 0.75, "")],
}

SHORT = """File type = "ooTextFile"
Object class = "TextGrid"

0
0.75
<exists>
1
"IntervalTier"
"phones"
0
0.75
2
0
0.5
"B"  ! a comment
0.5
0.75
""
"""


@pytest.fixture
def grid(tmp_path: Path) -> Path:
    path = tmp_path / "take.TextGrid"
    write_textgrid(path, TIERS, 0.0, 0.75)
    return path


def test_round_trip_is_exact(grid):
    tiers = read_textgrid(grid)
    assert tiers == TIERS  # Interval is a named tuple: equal to the plain tuples
    assert all(isinstance(i, Interval) for i in tiers["phones"])
    assert tiers["phones"][2].end == 1 / 3 and tiers["phones"][3].end == 0.1 + 0.45
    loaded = load_textgrid(grid)
    assert (loaded.xmin, loaded.xmax) == (0.0, 0.75)


def test_writing_is_deterministic_atomic_and_praat_shaped(grid, tmp_path):
    again = tmp_path / "again.TextGrid"
    write_textgrid(again, read_textgrid(grid), 0, 0.75)
    assert again.read_bytes() == grid.read_bytes()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["again.TextGrid", "take.TextGrid"]
    lines = grid.read_text(encoding="utf-8").splitlines()
    assert lines[:8] == [
        'File type = "ooTextFile"',
        'Object class = "TextGrid"',
        "",
        "xmin = 0 ",
        "xmax = 0.75 ",
        "tiers? <exists> ",
        "size = 2 ",
        "item []: ",
    ]
    assert '            text = "say ""back""' in lines


def test_an_invalid_tier_is_not_written(tmp_path):
    path = tmp_path / "gap.TextGrid"
    with pytest.raises(TextGridError, match=r"gap\.TextGrid: tier 'p' interval 2 starts at 0\.6"):
        write_textgrid(path, {"p": [(0, 0.5, "a"), (0.6, 1.0, "b")]}, 0, 1.0)
    with pytest.raises(TextGridError, match=r"tier 'p' last interval ends at 0\.9"):
        format_textgrid({"p": [(0, 0.9, "a")]}, 0, 1.0)
    with pytest.raises(TextGridError, match=r"tier 'p' has no intervals"):
        format_textgrid({"p": []}, 0, 1.0)
    assert list(tmp_path.iterdir()) == []


def line_of(text: str, fragment: str, occurrence: int = 1) -> int:
    lines = text.splitlines()
    hits = [n for n, line in enumerate(lines, start=1) if fragment in line]
    return hits[occurrence - 1]


def corrupt(path: Path, old: str, new: str, occurrence: int = 1) -> int:
    """Replace the `occurrence`-th line containing `old`; return its line number."""
    text = path.read_text(encoding="utf-8")
    number = line_of(text, old, occurrence)
    lines = text.splitlines(keepends=True)
    lines[number - 1] = lines[number - 1].replace(old, new)
    path.write_text("".join(lines), encoding="utf-8")
    return number


@pytest.mark.parametrize(
    ("old", "new", "occurrence", "message"),
    [
        ("xmax = 0.3 ", "xmax = abc ", 1, r"unreadable value 'abc'"),
        ("xmax = 0.3 ", "xmax = ", 1, r"missing value after '='"),
        ("xmax = 0.3 ", "xmax = 0.3x ", 1, r"unreadable value '0\.3x'"),
        ("xmin = 0.3 ", "xmin = 0.29 ", 1, r"interval 3 starts at 0\.29 .*\(intervals overlap\)"),
        ("xmin = 0.3 ", "xmin = 0.1 ", 1, r"before interval 2 starts at 0\.12 .*time order"),
        ("xmin = 0 ", "xmin = -0.5 ", 3, r"interval 1 starts at -0\.5, before the tier's xmin 0"),
        ("xmax = 0.75 ", "xmax = 0.8 ", 3, r"interval 5 ends at 0\.8, after the tier's xmax 0\.75"),
        ("xmin = 0.12 ", "xmin = 0.5 ", 1, r"interval 2 ends at 0\.3, not after its start 0\.5"),
        ('class = "IntervalTier"', 'class = "Tier"', 2, r"unknown tier class 'Tier'"),
        ("intervals: size = 5", "intervals: size = 2.5", 1, r"must be a whole number"),
    ],
)
def test_a_corrupted_file_names_the_file_and_line(grid, old, new, occurrence, message):
    number = corrupt(grid, old, new, occurrence)
    with pytest.raises(TextGridError, match=rf"take\.TextGrid:{number}: .*({message})"):
        read_textgrid(grid)


def test_an_unclosed_string_points_at_where_it_opened(grid):
    opened = corrupt(grid, 'text = "B"', 'text = "B')
    # The string runs on to the next quote (strings may span lines); the value after it fails.
    found = line_of(grid.read_text(encoding="utf-8"), 'text = "AE1"')
    with pytest.raises(
        TextGridError,
        match=rf"TextGrid:{found}: unreadable value 'AE1' "
        rf"\(is the string opened on line {opened} unclosed",
    ):
        read_textgrid(grid)
    grid.write_text('File type = "ooTextFile"\nObject class = "TextGrid\n', encoding="utf-8")
    with pytest.raises(TextGridError, match=r"TextGrid:2: unterminated string"):
        read_textgrid(grid)


def test_an_unclosed_string_in_a_long_file_fails_at_once(tmp_path):
    # A regular expression that backtracks would try 2**n splits of the text here.
    path = tmp_path / "long.TextGrid"
    path.write_text('File type = "ooTextFile"\nObject class = "TextGrid' + " a b\n" * 5000)
    with pytest.raises(TextGridError, match=r"long\.TextGrid:2: unterminated string"):
        read_textgrid(path)


def test_a_truncated_file_is_an_error(grid):
    text = grid.read_text(encoding="utf-8")
    grid.write_text(text[: text.index("intervals [3]")], encoding="utf-8")
    with pytest.raises(TextGridError, match=r"take\.TextGrid:\d+: unexpected end of file"):
        read_textgrid(grid)


def test_not_a_textgrid(tmp_path):
    path = tmp_path / "x.TextGrid"
    path.write_text('File type = "ooTextFile"\nObject class = "PitchTier"\n')
    with pytest.raises(TextGridError, match=r"x\.TextGrid:2: not a TextGrid"):
        read_textgrid(path)


def test_short_format_and_utf16_are_read(tmp_path):
    short = tmp_path / "short.TextGrid"
    short.write_text(SHORT, encoding="utf-8")
    expected = {"phones": [(0.0, 0.5, "B"), (0.5, 0.75, "")]}
    assert read_textgrid(short) == expected
    wide = tmp_path / "wide.TextGrid"
    write_textgrid(wide, TIERS, 0, 0.75)
    wide.write_bytes(wide.read_text(encoding="utf-8").encode("utf-16"))
    assert read_textgrid(wide) == TIERS


def test_point_tiers_are_skipped(tmp_path):
    text = SHORT.replace("<exists>\n1\n", "<exists>\n2\n") + (
        '"TextTier"\n"events"\n0\n0.75\n1\n0.4\n"click"\n'
    )
    path = tmp_path / "points.TextGrid"
    path.write_text(text, encoding="utf-8")
    assert list(read_textgrid(path)) == ["phones"]


# ---------------------------------------------------------------- what real tools write

# ELAN's "Export as Praat TextGrid": only annotations become intervals, so the tiers have gaps
# (before the first annotation, between two, after the last); an unused tier has size 0;
# Windows line ends. Gaps are silence: they read as empty-label intervals.
ELAN = """File type = "ooTextFile"
Object class = "TextGrid"

xmin = 0.0
xmax = 2.0
tiers? <exists>
size = 3
item []:
    item [1]:
        class = "IntervalTier"
        name = "phones"
        xmin = 0.0
        xmax = 2.0
        intervals: size = 3
        intervals [1]:
            xmin = 0.25
            xmax = 0.5
            text = "M"
        intervals [2]:
            xmin = 0.5
            xmax = 0.75
            text = "AE1"
        intervals [3]:
            xmin = 1.0
            xmax = 1.5
            text = "P"
    item [2]:
        class = "IntervalTier"
        name = "notes"
        xmin = 0.0
        xmax = 2.0
        intervals: size = 0
    item [3]:
        class = "IntervalTier"
        name = "words"
        xmin = 0.0
        xmax = 2.0
        intervals: size = 1
        intervals [1]:
            xmin = 0.25
            xmax = 1.5
            text = "map"
""".replace("\n", "\r\n")

ELAN_PHONES = [
    (0.0, 0.25, ""),
    (0.25, 0.5, "M"),
    (0.5, 0.75, "AE1"),
    (0.75, 1.0, ""),
    (1.0, 1.5, "P"),
    (1.5, 2.0, ""),
]


def test_an_elan_export_reads_with_its_gaps_as_silence(tmp_path):
    path = tmp_path / "elan.TextGrid"
    path.write_bytes(ELAN.encode("utf-8"))
    grid = load_textgrid(path)
    assert grid.tiers == {
        "phones": ELAN_PHONES,
        "notes": [],  # an empty tier is no reason to refuse the file
        "words": [(0.0, 0.25, ""), (0.25, 1.5, "map"), (1.5, 2.0, "")],
    }
    text = ELAN.replace("\r\n", "\n")
    label_of = {label: line_of(text, f'text = "{label}"') for label in ("M", "AE1", "P")}
    # A filled gap is placed at the interval after it (the last gap: at the last interval).
    assert grid.lines["phones"] == [label_of[x] for x in ("M", "M", "AE1", "P", "P", "P")]
    assert grid.tier_lines["notes"] == line_of(text, 'class = "IntervalTier"', 2)


def test_what_praatio_saves_without_empty_intervals_reads_back(tmp_path):
    """The aligners' way: open with includeEmptyIntervals=False, save with blank spaces left out
    (long and short format); the empty intervals come back as the gaps they became."""
    ours = tmp_path / "ours.TextGrid"
    write_textgrid(ours, TIERS, 0, 0.75)
    grid = praatio_textgrid.openTextgrid(str(ours), includeEmptyIntervals=False)
    grid.addTier(praatio_textgrid.PointTier("clicks", [(0.2, "a"), (0.4, "")], 0, 0.75))
    for form in ("long_textgrid", "short_textgrid"):
        saved = tmp_path / f"{form}.TextGrid"
        grid.save(str(saved), format=form, includeBlankSpaces=False)
        gapped = praatio_textgrid.openTextgrid(str(saved), includeEmptyIntervals=True)
        assert [len(gapped.getTier(n).entries) for n in TIERS] == [4, 1]  # the file has gaps
        assert read_textgrid(saved) == TIERS  # the point tier is skipped


PRAAT_UTF16 = """File type = "ooTextFile"
Object class = "TextGrid"

xmin = 0
xmax = 1.2
tiers? <exists>
size = 2
item []:
    item [1]:
        class = "IntervalTier"
        name = "phones"
        xmin = 0
        xmax = 1.2
        intervals: size = 3
        intervals [1]:
            xmin = 0
            xmax = 0.4
            text = ""
        intervals [2]:
            xmin = 0.4
            xmax = 0.8333333333333334
            text = "ʃ"
        intervals [3]:
            xmin = 0.8333333333333334
            xmax = 1.2
            text = "sil"
    item [2]:
        class = "TextTier"
        name = "tones"
        xmin = 0
        xmax = 1.2
        points: size = 1
        points [1]:
            number = 0.6
            mark = "H*"
"""
# Praat ends every line that holds a value with a space.
PRAAT_UTF16 = re.sub(r"(= .*|<exists>|\[\]:)$", r"\1 ", PRAAT_UTF16, flags=re.MULTILINE)
PRAAT_PHONES = [(0.0, 0.4, ""), (0.4, 0.8333333333333334, "ʃ"), (0.8333333333333334, 1.2, "sil")]


@pytest.mark.parametrize(
    ("encoding", "line_end"),
    [
        ("utf-16-be", "\n"),  # what Praat writes when a label is not ASCII
        ("utf-16-le", "\n"),
        ("utf-16-le", "\r\n"),
        ("utf-8", "\r\n"),
        ("utf-8", "\r"),
    ],
)
@pytest.mark.parametrize("bom", [True, False])
def test_praat_files_read_in_every_encoding_and_line_end(tmp_path, encoding, line_end, bom):
    path = tmp_path / "praat.TextGrid"
    text = ("\ufeff" if bom else "") + PRAAT_UTF16.replace("\n", line_end)
    path.write_bytes(text.encode(encoding))
    grid = load_textgrid(path)
    assert grid.tiers == {"phones": PRAAT_PHONES}
    assert grid.lines["phones"][1] == line_of(PRAAT_UTF16, 'text = "ʃ"')


# Praat's "Save as short text file" (values only, one a line); "-0" as some tools write it.
SHORT_TOOLS = """File type = "ooTextFile"
Object class = "TextGrid"

-0
1
<exists>
3
"IntervalTier"
"phones"
-0
1
2
-0
0.6
"AA1"
0.7
1
"sp"
"TextTier"
"events"
-0
1
0
"IntervalTier"
"words"
-0
1
0
"""


def test_a_short_file_with_minus_zero_and_a_point_tier(tmp_path):
    path = tmp_path / "short.TextGrid"
    path.write_text(SHORT_TOOLS, encoding="utf-8")
    grid = load_textgrid(path)
    assert grid.tiers == {"phones": [(0, 0.6, "AA1"), (0.6, 0.7, ""), (0.7, 1, "sp")], "words": []}
    times = [grid.xmin, grid.tiers["phones"][0].start]
    assert all(math.copysign(1, t) == 1 for t in times)  # -0 reads as 0: written back "0"
    again = tmp_path / "again.TextGrid"
    write_textgrid(again, {"phones": grid.tiers["phones"]}, grid.xmin, grid.xmax)
    assert "-0" not in again.read_text(encoding="utf-8")


def test_a_truncated_short_file_is_an_error(tmp_path):
    path = tmp_path / "short.TextGrid"
    path.write_text(SHORT_TOOLS[: SHORT_TOOLS.index('"sp"')], encoding="utf-8")
    with pytest.raises(TextGridError, match=r"short\.TextGrid:\d+: unexpected end of file"):
        read_textgrid(path)


def test_what_we_write_praatio_reads_identically(tmp_path):
    tiers = dict(TIERS, tiny=[(0, 5e-05, "a"), (5e-05, 0.75, "b")])  # no "5e-05" in the file
    path = tmp_path / "ours.TextGrid"
    write_textgrid(path, tiers, 0, 0.75)
    assert "e-05" not in path.read_text(encoding="utf-8")
    grid = praatio_textgrid.openTextgrid(str(path), includeEmptyIntervals=True)
    assert (grid.minTimestamp, grid.maxTimestamp) == (0, 0.75)
    assert grid.tierNames == tuple(tiers)
    for name, intervals in tiers.items():
        tier = grid.getTier(name)
        assert (tier.minTimestamp, tier.maxTimestamp) == (0, 0.75)
        assert [tuple(entry) for entry in tier.entries] == intervals  # exact floats
    assert read_textgrid(path) == tiers
