from __future__ import annotations

import contextlib
import re
from collections import Counter
from pathlib import Path

import pytest

from vtukit.speech.capture_script import (
    TAKE_ID,
    ScriptEntry,
    ScriptError,
    UnknownWordError,
    covering_takes,
    load_script,
    pronounce,
    script_transitions,
    take_transitions,
)
from vtukit.speech.visemes import load_map

ROOT = Path(__file__).resolve().parents[1]
# Entries per Table 4.3 group, counted in the thesis: 12 CVC words for each vowel viseme 1-10
# (plus "wow why yes" under 6), then 10, 9, ..., 2 carrier phrases for the consonant visemes.
TABLE_COUNTS = {**{v: 12 for v in range(1, 11)}, 6: 13, **{v: 21 - v for v in range(11, 20)}}
DOUBTFUL = {"v06_foeey", "v09_wothe", "v18_um_kong_we"}  # the table itself is ambiguous
# Non vowel-vowel transitions of thesis20 that no entry of Table 4.3 records: ER then R (ER is
# r-coloured already), OY before most consonants (its words are open: boy, coy, ...), and K/G/NG
# before P/B/M (the printed "um kong we" instead of the pattern's "um kong boo").
NOT_RECORDED = {(4, 11), (9, 11), (9, 13), (9, 14), (9, 16), (9, 17), (9, 18), (9, 19), (18, 19)}


@pytest.fixture(scope="module")
def entries():
    return load_script(ROOT / "config/capture_script.yaml")


@pytest.fixture(scope="module")
def thesis20():
    return load_map(ROOT / "config/visemes/thesis20.yaml")


def test_every_table_entry_is_there(entries):
    assert len(entries) == 175 == sum(TABLE_COUNTS.values())
    assert Counter(e.viseme for e in entries) == TABLE_COUNTS
    by_group = {}
    for entry in entries:
        by_group.setdefault(entry.viseme, []).append(entry.text)
    assert by_group[2] == [
        "bock",
        "cob",
        "rot",
        "tor",
        "choz",
        "sosh",
        "woth",
        "tho-oo",
        "fo-ee",
        "yoff",
        "hol",
        "loh",
    ]
    assert by_group[6][-1] == "wow why yes" and "you've" in by_group[6]
    assert by_group[11][0] == "hall roar la" and by_group[19] == ["see bomb yes", "ew bomb we"]
    assert by_group[18] == ["um kong we", "see kong yes", "ew kong we"]


def test_take_ids_are_unique_and_follow_the_convention(entries):
    takes = [e.take for e in entries]
    assert len(set(takes)) == len(takes)
    for entry in entries:
        assert TAKE_ID.match(entry.take)
        assert entry.take == f"v{entry.viseme:02d}_" + re.sub(r"[^a-z0-9]", "_", entry.text.lower())


def test_each_entry_records_its_groups_viseme(entries, thesis20):
    for entry in entries:
        assert entry.viseme in thesis20.sequence(entry.phones), entry.take
        assert len(entry.words) == len(entry.text.split())
    notes = {e.take for e in entries if e.note}
    assert notes >= DOUBTFUL


def test_phones_sources_are_honest(entries):
    for entry in entries:
        if entry.phones_source == "cmudict":
            assert pronounce(entry.text) == entry.words, entry.take
        else:
            with contextlib.suppress(UnknownWordError):  # or CMUdict says something else
                assert pronounce(entry.text) != entry.words, entry.take


def test_hand_pronunciations_realise_the_intended_transitions(entries, thesis20):
    words = {e.take: e.words for e in entries}
    assert words["v01_tha_oo"] == [["DH", "AE", "UW"]]
    assert words["v01_tar"] == [["T", "AE", "R"]]
    assert words["v02_bock"] == [["B", "AA", "K"]]
    assert words["v11_hall_roar_la"] == [["HH", "AO", "L"], ["R", "AO", "R"], ["L", "AA"]]
    assert {(12, 11), (11, 12)} <= take_transitions(_entry(entries, "v11_hall_roar_la"), thesis20)


def _entry(entries: list[ScriptEntry], take: str) -> ScriptEntry:
    return next(e for e in entries if e.take == take)


def test_the_script_covers_every_transition_but_vowel_pairs_and_a_few(entries, thesis20):
    recorded = script_transitions(entries, thesis20)
    everything = {(a, b) for a in thesis20.ids for b in thesis20.ids if a != b}
    vowels = thesis20.vowel_visemes
    missing = everything - recorded
    assert {t for t in missing if not set(t) <= vowels} == NOT_RECORDED
    assert all((0, v) in recorded and (v, 0) in recorded for v in thesis20.ids if v)
    assert len(missing - NOT_RECORDED) == 59  # vowel-vowel pairs not via the glides Y and W


def test_pronounce_uses_cmudicts_first_pronunciation_without_stress():
    assert pronounce("Why, anti-Dot!") == [["W", "AY"], ["AE", "N", "T", "IY"], ["D", "AA", "T"]]
    assert pronounce("you've") == [["Y", "UW", "V"]]
    with pytest.raises(UnknownWordError, match="'chize'"):
        pronounce("bike chize")


def test_covering_takes_cover_every_coverable_transition(entries, thesis20):
    cover = covering_takes(["antidisestablishmentarianism", "chaos"], entries, thesis20)
    assert cover.uncovered == [(3, 2)]  # chaos = K EY AA S: a vowel-vowel transition
    chosen = set().union(*(take_transitions(_entry(entries, t), thesis20) for t in cover.takes))
    assert set(cover.needed) - chosen == set(cover.uncovered)
    order = [e.take for e in entries]
    assert cover.takes == sorted(cover.takes, key=order.index)
    assert covering_takes(["antidisestablishmentarianism", "chaos"], entries, thesis20) == cover
    assert len(cover.takes) < len(cover.needed)


def test_covering_takes_is_greedy_with_ties_in_script_order(thesis20):
    def entry(take: str, text: str) -> ScriptEntry:
        return ScriptEntry(take, 0, text, pronounce(text), "cmudict")

    script = [entry("a", "bob"), entry("b", "bob"), entry("c", "bob cab"), entry("d", "cob")]
    cover = covering_takes(["bob"], script, thesis20)  # 0-19, 19-2, 2-19, 19-0
    assert cover.takes == ["a"] and cover.uncovered == []
    # "bob cab" records 6 of the 7 needed (all but 0-18, which only "cob" has): c first, then d.
    assert covering_takes(["bob", "cab"], script, thesis20).takes == ["c", "d"]
    assert covering_takes(["boy"], script, thesis20).uncovered == [(9, 0), (19, 9)]


def write_script(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "script.yaml"
    path.write_text(f"source: test\nentries:\n{body}")
    return path


GOOD = "  - {take: t1, viseme: 1, text: back, phones: [B, AE, K], phones_source: cmudict}\n"


def test_a_valid_small_script_loads(tmp_path):
    (entry,) = load_script(write_script(tmp_path, GOOD))
    assert entry.phones == ["B", "AE", "K"] and entry.words == [["B", "AE", "K"]]


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (GOOD + GOOD, r"take 't1': duplicate take id"),
        (GOOD.replace("t1", "-bad"), r"take '-bad': take id must match"),
        (GOOD.replace("AE", "AE1"), r"take 't1': phone 'AE1'"),
        (GOOD.replace("[B, AE, K]", '[B, AE, K, "|"]'), r"take 't1': empty word"),
        (GOOD.replace("back", "back up"), r"take 't1': 1 word\(s\) in phones, 2 in text"),
        (GOOD.replace("cmudict", "guess"), r"take 't1': phones_source"),
        (GOOD.replace("viseme: 1", "viseme: one"), r"take 't1': viseme"),
        (GOOD.replace("text: back, ", ""), r"take 't1': missing key\(s\) \['text'\]"),
    ],
)
def test_malformed_scripts_are_errors_naming_file_and_take(tmp_path, body, message):
    with pytest.raises(ScriptError, match=r"script\.yaml: " + message):
        load_script(write_script(tmp_path, body))
