from __future__ import annotations

from pathlib import Path

import pytest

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
        ("xmin = 0.3 ", "xmin = 0.31 ", 1, r"tier 'phones' interval 3 starts at 0\.31"),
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
