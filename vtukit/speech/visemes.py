"""Phoneme-to-viseme maps (config/visemes/*.yaml): phones -> visemes -> viseme transitions."""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from vtukit.core.yamlio import read_yaml

_STRESS = re.compile(r"\d+$")
_PHONE = re.compile(r"^[A-Z]+$")
_ASSIMILATION_MODES = ("next",)
_TOP_KEYS = {
    "name",
    "source",
    "silence",
    "silence_phones",
    "assimilate",
    "visemes",
    "vowel_visemes",
    "notes",
}
_VISEME_KEYS = {"label", "phones", "examples"}
DEFAULT_SILENCE_PHONES = ("", "sil", "sp", "spn")


class VisemeMapError(ValueError):
    """A viseme map file is malformed; the message names the file and the key or phone."""


class UnknownPhoneError(KeyError):
    """A phone that the viseme map does not know."""

    def __init__(self, phone: str, map_name: str) -> None:
        super().__init__(phone)
        self.phone = phone
        self.message = f"phone {phone!r} is not in viseme map {map_name!r}"

    def __str__(self) -> str:  # KeyError would print the repr of the message
        return self.message


def normalise_phone(phone: str) -> str:
    """'aa1' -> 'AA': strip whitespace and stress digits, upper-case."""
    return _STRESS.sub("", phone.strip()).upper()


@dataclass(frozen=True)
class Viseme:
    id: int
    label: str
    phones: tuple[str, ...]
    examples: tuple[str, ...]


@dataclass(frozen=True)
class VisemeMap:
    name: str
    source: str
    silence: int
    silence_phones: frozenset[str]  # normalised (upper case)
    visemes: dict[int, Viseme]
    vowel_visemes: frozenset[int]
    assimilate: dict[str, str]  # phone -> "next"
    notes: str = ""
    _phone_to_viseme: dict[str, int] = field(default_factory=dict, repr=False)

    @property
    def ids(self) -> list[int]:
        return sorted(self.visemes)

    def phones(self) -> set[str]:
        """Every phone the map handles: in a viseme or by an assimilation rule."""
        return set(self._phone_to_viseme) | set(self.assimilate)

    def per_phone(self, phones: Sequence[str]) -> list[int]:
        """One viseme per phone, assimilation applied (HH: next takes the following viseme)."""
        out: list[int] = []
        following = self.silence
        for phone in reversed(phones):
            key = normalise_phone(phone)
            viseme = following if key in self.assimilate else self._lookup(key)
            out.append(viseme)
            following = viseme
        return out[::-1]

    def viseme_of(self, phone: str, next_phone: str | None = None) -> int:
        """Viseme of one phone; an assimilated phone needs `next_phone` (else silence)."""
        context = [phone] if next_phone is None else [phone, next_phone]
        return self.per_phone(context)[0]

    def sequence(self, phones: Sequence[str]) -> list[int]:
        """Visemes of a phone sequence, repeated consecutive visemes merged."""
        return _merge_repeats(self.per_phone(phones))

    def transitions(self, phones: Sequence[str]) -> list[tuple[int, int]]:
        """Viseme transitions from neutral through the phones back to neutral, in order."""
        chain = _merge_repeats([self.silence, *self.sequence(phones), self.silence])
        return list(zip(chain[:-1], chain[1:], strict=True))

    def is_vowel(self, viseme: int) -> bool:
        if viseme not in self.visemes:
            raise KeyError(f"viseme {viseme} is not in viseme map {self.name!r}")
        return viseme in self.vowel_visemes

    def _lookup(self, key: str) -> int:
        if key in self.silence_phones:
            return self.silence
        try:
            return self._phone_to_viseme[key]
        except KeyError:
            raise UnknownPhoneError(key, self.name) from None


def _merge_repeats(visemes: Iterable[int]) -> list[int]:
    merged: list[int] = []
    for viseme in visemes:
        if not merged or merged[-1] != viseme:
            merged.append(viseme)
    return merged


def load_map(path: str | Path) -> VisemeMap:
    """Load and validate a viseme map YAML file."""
    path = Path(path)
    data = read_yaml(path, VisemeMapError)
    if not isinstance(data, dict):
        raise VisemeMapError(f"{path}: a viseme map must be a mapping")
    _require_keys(path, data)
    silence_phones = frozenset(
        normalise_phone(p)
        for p in _str_list(
            path, "silence_phones", data.get("silence_phones", DEFAULT_SILENCE_PHONES)
        )
    )
    assimilate = _assimilation_rules(path, data.get("assimilate") or {})
    visemes = _visemes(path, data["visemes"])
    phone_to_viseme = _phone_index(path, visemes, silence_phones, assimilate)
    silence = _int(path, "silence", data["silence"])
    if silence not in visemes:
        raise VisemeMapError(f"{path}: silence: viseme {silence} is not defined under visemes")
    vowels = frozenset(_int(path, "vowel_visemes", v) for v in data["vowel_visemes"] or [])
    for vowel in sorted(vowels):
        if vowel not in visemes or vowel == silence:
            raise VisemeMapError(f"{path}: vowel_visemes: {vowel} is not a non-silence viseme id")
    return VisemeMap(
        name=str(data["name"]),
        source=str(data["source"]),
        silence=silence,
        silence_phones=silence_phones,
        visemes=visemes,
        vowel_visemes=vowels,
        assimilate=assimilate,
        notes=str(data.get("notes") or ""),
        _phone_to_viseme=phone_to_viseme,
    )


def _require_keys(path: Path, data: dict) -> None:
    missing = {"name", "source", "silence", "visemes", "vowel_visemes"} - set(data)
    if missing:
        raise VisemeMapError(f"{path}: missing key(s) {sorted(missing)}")
    unknown = set(data) - _TOP_KEYS
    if unknown:
        raise VisemeMapError(f"{path}: unknown key(s) {sorted(map(str, unknown))}")


def _int(path: Path, key: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise VisemeMapError(f"{path}: {key}: expected an integer viseme id, got {value!r}")
    return value


def _str_list(path: Path, key: str, value: Any) -> list[str]:
    if not isinstance(value, (list, tuple)) or not all(isinstance(v, str) for v in value):
        raise VisemeMapError(f"{path}: {key}: expected a list of strings, got {value!r}")
    return list(value)


def _assimilation_rules(path: Path, rules: Any) -> dict[str, str]:
    if not isinstance(rules, dict):
        raise VisemeMapError(f"{path}: assimilate: expected a mapping phone -> mode")
    out = {}
    for phone, mode in rules.items():
        key = f"assimilate.{phone}"
        _check_phone(path, key, phone)
        if mode not in _ASSIMILATION_MODES:
            raise VisemeMapError(
                f"{path}: {key}: mode {mode!r} is not one of {_ASSIMILATION_MODES}"
            )
        out[phone] = mode
    return out


def _check_phone(path: Path, key: str, phone: Any) -> None:
    if not isinstance(phone, str) or not _PHONE.match(phone):
        raise VisemeMapError(
            f"{path}: {key}: phone {phone!r} is not upper-case ARPAbet without stress digits"
        )


def _visemes(path: Path, raw: Any) -> dict[int, Viseme]:
    if not isinstance(raw, dict) or not raw:
        raise VisemeMapError(f"{path}: visemes: expected a non-empty mapping id -> viseme")
    visemes = {}
    for vid, spec in raw.items():
        key = f"visemes.{vid}"
        _int(path, key, vid)
        if not isinstance(spec, dict) or "label" not in spec:
            raise VisemeMapError(f"{path}: {key}: expected {{label, phones, examples}}")
        unknown = set(spec) - _VISEME_KEYS
        if unknown:
            raise VisemeMapError(f"{path}: {key}: unknown key(s) {sorted(map(str, unknown))}")
        phones = _str_list(path, f"{key}.phones", spec.get("phones") or [])
        for phone in phones:
            _check_phone(path, f"{key}.phones", phone)
        examples = _str_list(path, f"{key}.examples", spec.get("examples") or [])
        visemes[vid] = Viseme(vid, str(spec["label"]), tuple(phones), tuple(examples))
    return visemes


def _phone_index(
    path: Path,
    visemes: dict[int, Viseme],
    silence_phones: frozenset[str],
    assimilate: dict[str, str],
) -> dict[str, int]:
    index: dict[str, int] = {}
    for viseme in visemes.values():
        key = f"visemes.{viseme.id}.phones"
        for phone in viseme.phones:
            if phone in index:
                raise VisemeMapError(
                    f"{path}: {key}: phone {phone!r} is already in viseme {index[phone]}"
                )
            if phone in silence_phones or phone in assimilate:
                raise VisemeMapError(
                    f"{path}: {key}: phone {phone!r} is also a silence phone or assimilated"
                )
            index[phone] = viseme.id
    return index
