"""User lexicons in CMUdict format: pronunciations for words the dictionaries lack.

One word per line, `WORD  PH1 PH2 ...` (ARPAbet, stress digits allowed and dropped); lines
starting with ';;;' or '#' and text after '#' are comments. A word listed more than once keeps
its line without a '(N)' variant suffix, else its first line. Words are lower-cased.
"""

from __future__ import annotations

import re
from pathlib import Path

from vtukit.speech.capture_script import arpabet_phones
from vtukit.speech.visemes import normalise_phone

_LINE = re.compile(r"^(\S+?)(?:\((\d+)\))?\s+(.+)$")


class LexiconError(ValueError):
    """A lexicon file that cannot be read; the message names the file and line."""


def load_lexicon(path: str | Path) -> dict[str, list[str]]:
    """word -> ARPAbet phones without stress."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise LexiconError(f"{path}: cannot read the lexicon ({exc})") from None
    lexicon: dict[str, list[str]] = {}
    plain: set[str] = set()  # words whose line without a (N) suffix has been read
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line or line.startswith(";;;"):
            continue
        match = _LINE.match(line)
        if not match:
            raise LexiconError(f"{path}:{number}: expected 'WORD  PH1 PH2 ...', got {raw!r}")
        word, variant = match.group(1).lower(), match.group(2)
        phones = [_phone(path, number, p) for p in match.group(3).split()]
        if variant is None and word not in plain:
            lexicon[word] = phones
            plain.add(word)
        elif word not in lexicon:
            lexicon[word] = phones
    return lexicon


def _phone(path: Path, number: int, phone: str) -> str:
    plain = normalise_phone(phone)
    if plain not in arpabet_phones():
        raise LexiconError(f"{path}:{number}: {phone!r} is not an ARPAbet phone")
    return plain
