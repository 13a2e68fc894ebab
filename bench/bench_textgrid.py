"""vtukit's TextGrid reader against praatio's (issue 17): parse time, and what each says of
broken files.

Usage: .venv/bin/python bench/bench_textgrid.py [--repeats 5]
Writes its files to a temporary folder: a take's alignment (2 tiers, 40 phones), a long session
(3 tiers of 5000 intervals) in the long format, the short format and UTF-16 BE; then broken or
unusual variants of the take. Prints the best-of-N time of each reader and their ratio.
"""

from __future__ import annotations

import argparse
import tempfile
import time
import warnings
from collections.abc import Callable
from pathlib import Path

from praatio import textgrid as praatio_textgrid

from vtukit.speech.textgrid import format_textgrid, read_textgrid


def _tiers(n: int, names: tuple[str, ...]) -> dict[str, list[tuple[float, float, str]]]:
    step = 0.01
    return {
        name: [(k * step, (k + 1) * step, "" if k % 5 == 0 else f"AA{k % 3}") for k in range(n)]
        for name in names
    }


def _short(text_long: str) -> str:
    """Praat's short format: the values of the long format, one a line."""
    values = []
    for line in text_long.splitlines()[3:]:
        value = line.split("=", 1)[1].strip() if "=" in line else line.strip()
        if value and not value.endswith(":"):
            values.append(value)
    return 'File type = "ooTextFile"\nObject class = "TextGrid"\n\n' + "\n".join(values) + "\n"


def _files(folder: Path) -> dict[str, Path]:
    take = format_textgrid(_tiers(40, ("phones", "words")), 0, 0.4)
    session = format_textgrid(_tiers(5000, ("phones", "words", "syllables")), 0, 50.0)
    texts = {
        "take (2 tiers x 40)": take.encode(),
        "session long (3 x 5000)": session.encode(),
        "session short": _short(session).encode(),
        "session UTF-16 BE": ("\ufeff" + session).encode("utf-16-be"),
    }
    paths = {}
    for k, (name, data) in enumerate(texts.items()):
        paths[name] = folder / f"speed{k}.TextGrid"
        paths[name].write_bytes(data)
    return paths


def _best(read: Callable[[Path], object], path: Path, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        read(path)
        times.append(time.perf_counter() - start)
    return min(times)


def _praatio(path: Path) -> dict[str, list[tuple]]:
    grid = praatio_textgrid.openTextgrid(str(path), includeEmptyIntervals=True)
    return {name: [tuple(e) for e in grid.getTier(name).entries] for name in grid.tierNames}


def _speed(folder: Path, repeats: int) -> None:
    print(f"{'file':26s} {'vtukit ms':>10s} {'praatio ms':>11s} {'praatio/vtukit':>15s}")
    for name, path in _files(folder).items():
        ours, theirs = _best(read_textgrid, path, repeats), _best(_praatio, path, repeats)
        assert {k: list(v) for k, v in read_textgrid(path).items()} == _praatio(path)
        print(f"{name:26s} {1e3 * ours:10.2f} {1e3 * theirs:11.2f} {theirs / ours:15.2f}")


def _variants() -> dict[str, str]:
    text = format_textgrid(
        {"phones": [(0, 0.5, ""), (0.5, 0.6, "M"), (0.6, 0.7, "B"), (0.7, 1.0, "")]}, 0, 1.0
    )
    return {
        "truncated after 2 of 4": text[: text.index("intervals [3]")],
        "truncated mid-interval": text[: text.index("intervals [3]") + 40],
        "size = 4 says 7": text.replace("intervals: size = 4", "intervals: size = 7"),
        "overlap": text.replace("xmax = 0.6 ", "xmax = 0.65 ", 1),
        "interval reversed": text.replace("xmax = 0.6 ", "xmax = 0.45 ", 1),
        "unreadable number": text.replace("xmax = 0.6 ", "xmax = abc ", 1),
        "domain from -0.25": text.replace("xmin = 0 ", "xmin = -0.25 "),
        "time 5e-05": text.replace("xmax = 0.5 ", "xmax = 5e-05 ", 1).replace(
            "xmin = 0.5 ", "xmin = 5e-05 ", 1
        ),
        "label ' M '": text.replace('"M"', '" M "'),
        "Latin-1 (older Praat)": text.replace('"M"', '"é"'),
        "not a TextGrid": text.replace('"TextGrid"', '"PitchTier"'),
    }


def _outcome(read: Callable[[Path], object], path: Path) -> str:
    try:
        tiers = read(path)
    except Exception as exc:  # noqa: BLE001 - reporting whatever each reader raises
        message = str(exc).replace(str(path.parent) + "/", "").splitlines()[0]
        return f"{type(exc).__name__}: {message[:90]}"
    return "read " + str([tuple(i) for i in tiers["phones"]])[:90]


def _broken(folder: Path) -> None:
    for name, text in _variants().items():
        path = folder / "broken.TextGrid"
        path.write_text(text, encoding="latin-1" if "Latin-1" in name else "utf-8")
        print(f"{name}\n    vtukit:  {_outcome(read_textgrid, path)}")
        print(f"    praatio: {_outcome(_praatio, path)}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    warnings.simplefilter("ignore")  # praatio warns on tier/grid domain differences
    with tempfile.TemporaryDirectory() as folder:
        _speed(Path(folder), args.repeats)
        print()
        _broken(Path(folder))


if __name__ == "__main__":
    main()
