"""Forced alignment of known text to speech audio: words and ARPAbet phones with their times.

PocketSphinx (PyPI `pocketsphinx` 5) aligns with the en-US acoustic model and dictionary it
ships, offline. Audio is read with soundfile (WAV, FLAC, OGG, MP3), mixed to mono, resampled to
the model's 16 kHz (scipy.signal.resample_poly), padded with 0.3 s of silence at both ends (the
model expects to start and end in silence) and given a -61 dBFS noise floor with a fixed seed
(PocketSphinx loses its way in digital silence; the seed keeps results byte-identical). Two
passes: words (`set_align_text`), then phones (`set_alignment`); times are frames of 10 ms.

Each word's pronunciation: the user lexicon first (CMUdict format, vtukit.speech.lexicon), then
PocketSphinx's dictionary (the aligner may pick among its variants), then the `cmudict`
package; words in none of them raise one error listing them all.

The text must fit the audio, else AlignmentError: the aligner finds no path through all the
words; or its mean acoustic score per speech frame is below `align.min_score`; or a stretch it
labels silence holds UNCOVERED_SPEECH_S of audio as loud as the words (speech the text does not
cover); or a phone lasts longer than `align.max_phone_s` (noise read as one long word).

Output (`Alignment.tiers()`): tier "words" (the words as given, lower-cased; "" between them)
and tier "phones" (ARPAbet without stress; "sil" for silence and noise), both tiling
[0, duration of the audio].

From other stages (synthesis from audio): `align_file(path, text, lexicon)` or
`shared_aligner().align(samples, rate, text, lexicon)` -> Alignment (`.phones`, `.words`:
(start s, end s, label)); `write_alignment(path, alignment)` writes the TextGrid; the lexicon
is `vtukit.speech.lexicon.load_lexicon(path)`.
"""

from __future__ import annotations

import argparse
import functools
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np

from vtukit.core.config import ConfigError, resolve, section_defaults
from vtukit.speech.capture_script import cmudict_phones
from vtukit.speech.visemes import normalise_phone

SAMPLE_RATE = 16000  # the bundled en-US model's rate
FRAME_RATE = 100  # PocketSphinx frames per second
AUDIO_SUFFIXES = (".wav", ".flac", ".ogg", ".mp3")
AUDIO_NAMES = tuple(f"audio{suffix}" for suffix in AUDIO_SUFFIXES)
SILENCE_PHONE = "sil"
SILENCE_WORD = ""
PAD_S = 0.3
# uniform noise of +-30 of 32767 (-61 dBFS): the model was trained on recordings with a noise
# floor; in digital silence (synthetic speech, gated recordings) it misplaces words by 0.3 s
NOISE_FLOOR = 30.0
# this much loud audio in a pause, away from its edges (the words' boundaries are not exact),
# means words are missing from the text
UNCOVERED_SPEECH_S = 0.1
PAUSE_EDGE_S = 0.08
MIN_PAUSE_S = 0.15  # quiet at least this long is a pause, not a stop's closure
MAX_QUIET_ONSET_S = 0.05  # quiet lead (a stop's closure) a word keeps after a pause
_EDGE_PUNCTUATION = '.,;:!?"()[]'
_VARIANT = re.compile(r"\(\d+\)$")

Interval = tuple[float, float, str]


class _Entry(NamedTuple):
    name: str
    start: int  # frames
    duration: int
    score: int
    children: tuple[_Entry, ...]


class AudioError(ValueError):
    """Audio that cannot be read; the message names the file."""


class AlignmentError(ValueError):
    """Text that cannot be aligned to the audio; the message names the audio and says why."""


@dataclass(frozen=True)
class Alignment:
    duration: float  # seconds: the tiers span [0, duration]
    words: tuple[Interval, ...]
    phones: tuple[Interval, ...]
    score: float  # mean acoustic log-likelihood per speech frame (PocketSphinx units)

    def tiers(self) -> dict[str, list[Interval]]:
        """Tiers "words" (none for recognized phones: vtukit.speech.recognize) and "phones"."""
        words = {"words": list(self.words)} if self.words else {}
        return {**words, "phones": list(self.phones)}

    def spoken_words(self) -> list[str]:
        return [label for _, _, label in self.words if label != SILENCE_WORD]


# ---------------------------------------------------------------- audio


def read_audio(path: str | Path) -> tuple[np.ndarray, int]:
    """(mono float samples in [-1, 1], sample rate) of a WAV, FLAC, OGG or MP3 file."""
    import soundfile

    path = Path(path)
    if path.suffix.lower() not in AUDIO_SUFFIXES:
        raise AudioError(
            f"{path}: unsupported audio format {path.suffix or '(no suffix)'!r} "
            f"(expected {', '.join(AUDIO_SUFFIXES)})"
        )
    if not path.is_file():
        raise AudioError(f"{path}: no such audio file")
    try:
        samples, rate = soundfile.read(path, dtype="float32", always_2d=True)
    except (soundfile.LibsndfileError, RuntimeError, TypeError, ValueError) as exc:
        raise AudioError(f"{path}: unreadable audio ({exc})") from None
    if samples.shape[0] == 0:
        raise AudioError(f"{path}: the audio has no samples")
    mono = samples.mean(axis=1)
    if not np.isfinite(mono).all():
        raise AudioError(f"{path}: the audio has non-finite samples")
    return mono, int(rate)


def to_model_rate(samples: np.ndarray, rate: int) -> np.ndarray:
    """Samples resampled to the model's 16 kHz (polyphase, exact rational ratio)."""
    if rate == SAMPLE_RATE:
        return np.asarray(samples, dtype=np.float32)
    from scipy.signal import resample_poly

    common = np.gcd(SAMPLE_RATE, rate)
    return resample_poly(samples, SAMPLE_RATE // common, rate // common).astype(np.float32)


def _padded(samples16k: np.ndarray) -> np.ndarray:
    pad = np.zeros(int(PAD_S * SAMPLE_RATE), dtype=np.float32)
    return np.concatenate([pad, samples16k, pad])


def _pcm(padded: np.ndarray) -> bytes:
    """16-bit PCM with a noise floor (fixed seed)."""
    signal = padded * 32767.0
    signal += np.random.default_rng(0).uniform(-NOISE_FLOOR, NOISE_FLOOR, signal.size)
    return np.clip(np.round(signal), -32768, 32767).astype("<i2").tobytes()


def model_pcm(samples: np.ndarray, rate: int) -> bytes:
    """Mono `samples` at `rate` Hz as the decoder takes them: 16 kHz, padded, 16-bit PCM."""
    return _pcm(_padded(to_model_rate(samples, rate)))


def decode(decoder, pcm: bytes) -> None:
    """One utterance through a PocketSphinx `decoder` (its search set up beforehand)."""
    decoder.start_utt()
    decoder.process_raw(pcm, full_utt=True)
    decoder.end_utt()


# ---------------------------------------------------------------- text


def words_of(text: str) -> list[str]:
    """Words of `text`: split on white space, edge punctuation stripped, lower-cased."""
    words = [token.strip(_EDGE_PUNCTUATION).lower() for token in text.split()]
    return [word for word in words if word]


# ---------------------------------------------------------------- the aligner


class Aligner:
    """The acoustic model, loaded once (~0.4 s); `align` as many utterances as needed."""

    def __init__(self, min_score: float | None = None, max_phone_s: float | None = None) -> None:
        from pocketsphinx import Decoder

        settings = section_defaults("align")
        self.min_score = settings["min_score"] if min_score is None else float(min_score)
        self.max_phone_s = settings["max_phone_s"] if max_phone_s is None else float(max_phone_s)
        # bestpath off: PocketSphinx's own `align` command does the same (its lattice pass
        # can return a path that skips words)
        self._decoder = Decoder(
            samprate=SAMPLE_RATE, lm=None, bestpath=False, loglevel="FATAL", dither=False
        )
        self._added: set[str] = set()

    def align(
        self,
        samples: np.ndarray,
        rate: int,
        text: str | Sequence[str],
        lexicon: Mapping[str, Sequence[str]] | None = None,
        source: str = "audio",
    ) -> Alignment:
        """Align `text` (a string, or its words) to mono `samples` at `rate` Hz. `source`
        names the audio in error messages."""
        words = words_of(text) if isinstance(text, str) else [w.lower() for w in text]
        if not words:
            raise AlignmentError(f"{source}: no words in the text {text!r}")
        names = self._dictionary_names(words, lexicon or {}, source)
        duration = len(samples) / rate
        if duration < 0.1:
            raise AlignmentError(f"{source}: the audio is {duration:.3f} s long, too short")
        audio = to_model_rate(samples, rate)
        padded = _padded(audio)
        entries = self._decode(_pcm(padded), names, source)
        loud = _loud_frames(_frame_levels(padded), entries)
        entries = _trim_quiet_onsets(entries, loud)
        alignment = _alignment(entries, names, words, duration, source)
        self._check_fit(alignment, entries, loud, source)
        return alignment

    # -- dictionary

    def _dictionary_names(
        self, words: Sequence[str], lexicon: Mapping[str, Sequence[str]], source: str
    ) -> list[str]:
        """The decoder's dictionary entry for every word (lexicon words added under a name
        that encodes their phones, so an earlier utterance's lexicon never leaks into this)."""
        names, missing = [], []
        for word in words:
            if word in lexicon:
                names.append(self._add(word, [normalise_phone(p) for p in lexicon[word]]))
            elif self._decoder.lookup_word(word) is not None:
                names.append(word)
            elif (phones := cmudict_phones(word)) is not None:
                names.append(self._add(word, phones))
            elif word not in missing:
                missing.append(word)
        if missing:
            listed = ", ".join(repr(w) for w in missing)
            raise AlignmentError(
                f"{source}: not in the pronouncing dictionaries: {listed}. Add them to a lexicon "
                "file in CMUdict format (one line per word: WORD  PH1 PH2 ...) and pass it with "
                "--lexicon FILE (config key align.lexicon)"
            )
        return names

    def _add(self, word: str, phones: Sequence[str]) -> str:
        name = f"{word}__{'_'.join(phones)}"
        if name not in self._added:
            try:
                self._decoder.add_word(name, " ".join(phones), True)
            except RuntimeError as exc:
                raise AlignmentError(f"word {word!r}: phones {' '.join(phones)}: {exc}") from None
            self._added.add(name)
        return name

    # -- decoding

    def _decode(self, pcm: bytes, names: Sequence[str], source: str) -> list[_Entry]:
        """Word entries (with their phones) of the two-pass alignment."""
        decoder = self._decoder
        no_fit = AlignmentError(
            f"{source}: the text does not fit the audio (the aligner found no path through "
            "all its words: are words missing, extra or in another order?)"
        )
        try:
            decoder.set_align_text(" ".join(names))
            decode(decoder, pcm)
            hyp = decoder.hyp()
            if hyp is None or [_VARIANT.sub("", w) for w in hyp.hypstr.split()] != list(names):
                raise no_fit
            decoder.set_alignment()
            decode(decoder, pcm)
            alignment = decoder.get_alignment()
        except RuntimeError:
            raise no_fit from None
        if alignment is None:
            raise no_fit
        # copied out: the entries point into the alignment, freed with it
        return [
            _Entry(
                word.name,
                word.start,
                word.duration,
                word.score,
                tuple(
                    _Entry(phone.name, phone.start, phone.duration, phone.score, ())
                    for phone in word
                ),
            )
            for word in alignment
        ]

    # -- fit

    def _check_fit(
        self, alignment: Alignment, entries: Sequence[_Entry], loud: np.ndarray, source: str
    ) -> None:
        if alignment.score < self.min_score:
            raise AlignmentError(
                f"{source}: the text does not fit the audio (mean acoustic score "
                f"{alignment.score:.1f} per speech frame, below align.min_score {self.min_score})"
            )
        stretch = _uncovered_speech(entries, loud)
        if stretch:
            raise AlignmentError(
                f"{source}: the text does not fit the audio: {stretch[0]:.2f}-{stretch[1]:.2f} s "
                "sounds like speech but no word of the text is aligned there (words missing from "
                "the text, or the aligner lost its way)"
            )
        longest = max((p for p in alignment.phones if p[2] != SILENCE_PHONE), key=_length)
        if _length(longest) > self.max_phone_s:
            raise AlignmentError(
                f"{source}: the text does not fit the audio: phone {longest[2]} of "
                f"{longest[0]:.2f}-{longest[1]:.2f} s is longer than align.max_phone_s "
                f"{self.max_phone_s} s (is the audio this text spoken?)"
            )


@functools.cache
def shared_aligner(min_score: float | None = None, max_phone_s: float | None = None) -> Aligner:
    """One aligner per process and settings (the model loads once)."""
    return Aligner(min_score, max_phone_s)


# ---------------------------------------------------------------- entries -> tiers


def _length(span: Interval) -> float:
    return span[1] - span[0]


def _is_filler(name: str) -> bool:
    return name.startswith(("<", "[", "+")) or name.upper() == "SIL"


def _alignment(
    entries: Sequence[_Entry],
    names: Sequence[str],
    words: Sequence[str],
    duration: float,
    source: str,
) -> Alignment:
    word_spans, phone_spans = [], []
    score, frames, k = 0, 0, 0
    for entry in entries:
        if _is_filler(entry.name):
            continue
        if k >= len(names) or _VARIANT.sub("", entry.name) != names[k]:
            raise AlignmentError(f"{source}: the aligner returned {entry.name!r} out of order")
        word_spans.append((*_seconds(entry.start, entry.duration, duration), words[k]))
        for phone in entry.children:
            label = SILENCE_PHONE if _is_filler(phone.name) else phone.name
            phone_spans.append((*_seconds(phone.start, phone.duration, duration), label))
            if label != SILENCE_PHONE:
                score, frames = score + phone.score, frames + phone.duration
        k += 1
    if k != len(names) or any(end <= start for start, end, _ in word_spans):
        raise AlignmentError(f"{source}: the text does not fit the audio (words left out)")
    return Alignment(
        duration=duration,
        words=tuple(_tile(word_spans, duration, SILENCE_WORD)),
        phones=tuple(_tile(phone_spans, duration, SILENCE_PHONE)),
        score=score / max(frames, 1),
    )


def _seconds(start: int, length: int, duration: float) -> tuple[float, float]:
    pad = round(PAD_S * FRAME_RATE)
    begin = min(max((start - pad) / FRAME_RATE, 0.0), duration)
    end = min(max((start + length - pad) / FRAME_RATE, 0.0), duration)
    return begin, end


def _tile(spans: Sequence[Interval], duration: float, silence: str) -> list[Interval]:
    """Spans in time order with the gaps filled by `silence` and adjacent silences merged."""
    out: list[Interval] = []

    def add(start: float, end: float, label: str) -> None:
        if end <= start:
            return
        if out and label == silence and out[-1][2] == silence:
            out[-1] = (out[-1][0], end, silence)
        else:
            out.append((start, end, label))

    cursor = 0.0
    for start, end, label in spans:
        add(cursor, start, silence)
        add(max(start, cursor), end, label)
        cursor = max(cursor, end)
    add(cursor, duration, silence)
    return out


def _frame_levels(padded: np.ndarray) -> np.ndarray:
    """Level (dB) of every 10 ms frame of the padded audio (without the added noise floor),
    indexed like PocketSphinx frames."""
    samples = padded.astype(np.float64)
    hop = SAMPLE_RATE // FRAME_RATE
    count = len(samples) // hop
    power = np.square(samples[: count * hop]).reshape(count, hop).mean(axis=1)
    return 10 * np.log10(power + 1e-12)


def _word_frames(entries: Sequence[_Entry], count: int) -> np.ndarray:
    inside = np.zeros(count, dtype=bool)
    for entry in entries:
        if not _is_filler(entry.name):
            inside[entry.start : entry.start + entry.duration] = True
    return inside


def _loud_frames(levels: np.ndarray, entries: Sequence[_Entry]) -> np.ndarray:
    """Frames louder than halfway (in dB) from the audio's quiet floor (the padding aside) to
    the words' median."""
    inside = _word_frames(entries, len(levels))
    pad = round(PAD_S * FRAME_RATE)
    audio = levels[pad : len(levels) - pad]
    if not inside.any() or audio.size == 0:
        return np.zeros(len(levels), dtype=bool)
    return levels > (np.percentile(audio, 5) + np.median(levels[inside])) / 2


def _trim_quiet_onsets(entries: Sequence[_Entry], loud: np.ndarray) -> list[_Entry]:
    """A word after a pause may start with a stop whose closure the aligner stretches over the
    pause (up to 0.3 s early on espeak-ng speech): a word whose first phone starts with at least
    MIN_PAUSE_S of quiet keeps MAX_QUIET_ONSET_S of it (shorter quiet is a stop's closure)."""
    keep, pause = round(MAX_QUIET_ONSET_S * FRAME_RATE), round(MIN_PAUSE_S * FRAME_RATE)
    out = []
    for entry in entries:
        if _is_filler(entry.name) or not entry.children:
            out.append(entry)
            continue
        first = entry.children[0]
        cut = _quiet_lead(~loud[first.start : first.start + first.duration - 1], pause) - keep
        if cut > 0:
            first = first._replace(start=first.start + cut, duration=first.duration - cut)
            entry = entry._replace(
                start=entry.start + cut,
                duration=entry.duration - cut,
                children=(first, *entry.children[1:]),
            )
        out.append(entry)
    return out


def _quiet_lead(quiet: np.ndarray, pause: int) -> int:
    """Frames up to the end of a run of >= `pause` quiet frames starting in the first three
    (the previous word's last frames may reach into the phone), else 0."""
    starts = np.flatnonzero(quiet[:3])
    if starts.size == 0:
        return 0
    begin = int(starts[0])
    run = int(np.argmin(np.append(quiet[begin:], False)))
    return begin + run if run >= pause else 0


def _uncovered_speech(entries: Sequence[_Entry], loud: np.ndarray) -> tuple[float, float] | None:
    """(start, end) s of a pause between words with UNCOVERED_SPEECH_S of loud frames more than
    PAUSE_EDGE_S away from the words."""
    inside = _word_frames(entries, len(loud))
    need, edge = round(UNCOVERED_SPEECH_S * FRAME_RATE), round(PAUSE_EDGE_S * FRAME_RATE)
    pad = round(PAD_S * FRAME_RATE)
    edges = np.flatnonzero(np.diff(np.concatenate([[1], inside.astype(np.int8), [1]])))
    for start, end in zip(edges[::2], edges[1::2], strict=True):  # runs outside the words
        if np.count_nonzero(loud[start + edge : end - edge]) >= need:
            return max(start - pad, 0) / FRAME_RATE, max(end - pad, 0) / FRAME_RATE
    return None


# ---------------------------------------------------------------- files


def align_file(
    audio_path: str | Path,
    text: str | Sequence[str],
    lexicon: Mapping[str, Sequence[str]] | None = None,
    aligner: Aligner | None = None,
    offset: float = 0.0,
) -> Alignment:
    """Align an audio file. `offset` (s): the audio time of the take's frame 0; positive = the
    audio starts before frame 0 (that lead-in is dropped), negative = after (silence first)."""
    samples, rate = read_audio(audio_path)
    lead = round(max(offset, 0.0) * rate)
    if lead >= len(samples):
        raise AudioError(f"{audio_path}: audio offset {offset} s is past the end of the audio")
    aligner = aligner or shared_aligner()
    alignment = aligner.align(samples[lead:], rate, text, lexicon, source=str(audio_path))
    return delayed(alignment, -offset) if offset < 0 else alignment


def delayed(alignment: Alignment, seconds: float) -> Alignment:
    """The alignment starting `seconds` later, with silence before it."""

    def shift(spans: Sequence[Interval], silence: str) -> tuple[Interval, ...]:
        moved = [(a + seconds, b + seconds, label) for a, b, label in spans]
        return tuple(_tile(moved, alignment.duration + seconds, silence))

    return Alignment(
        duration=alignment.duration + seconds,
        words=shift(alignment.words, SILENCE_WORD) if alignment.words else (),
        phones=shift(alignment.phones, SILENCE_PHONE),
        score=alignment.score,
    )


def write_alignment(path: str | Path, alignment: Alignment) -> None:
    """The alignment as a Praat TextGrid (tiers words, phones), atomically."""
    from vtukit.speech.textgrid import write_textgrid

    write_textgrid(path, alignment.tiers(), 0.0, alignment.duration)


# ---------------------------------------------------------------- capture takes


def find_audio(take_dir: str | Path) -> Path | None:
    """The take's audio file (audio.wav, .flac, .ogg or .mp3), or None."""
    found = [Path(take_dir) / name for name in AUDIO_NAMES if (Path(take_dir) / name).is_file()]
    if len(found) > 1:
        raise AudioError(
            f"{take_dir}: more than one audio file ({', '.join(p.name for p in found)})"
        )
    return found[0] if found else None


def take_text(config: dict, take: str) -> tuple[str, dict[str, list[str]]]:
    """What a take says and the pronunciations it was recorded with: config `align.text`,
    else the capture-script entry with that take id (its phones), else the direct word."""
    from vtukit.speech.study import script_entries, take_spec

    if take in config["align"]["text"]:
        return config["align"]["text"][take], {}
    entries = {entry.take: entry for entry in script_entries(config)}
    if take in entries:
        entry = entries[take]
        return entry.text, dict(zip(words_of(entry.text), entry.words, strict=False))
    try:
        spec = take_spec(config, take)
    except ConfigError:
        raise ConfigError(
            f"take {take!r}: no text to align its audio with (not in the capture script, not a "
            "direct word): give it in config align.text"
        ) from None
    return spec.text, dict(zip(words_of(spec.text), (list(w) for w in spec.words), strict=False))


def align_input(config: dict, participant: str, take: str) -> dict[str, str | list[str]]:
    """Inputs of rule align: the take's audio file and the configured lexicon (if any)."""
    take_dir = Path(config["data_dir"]) / participant / "takes" / take
    audio = find_audio(take_dir)
    if audio is None:
        raise AudioError(f"{take_dir}: no audio file ({', '.join(AUDIO_NAMES)}) to align")
    lexicon = config["align"]["lexicon"]
    return {"audio": str(audio), "lexicon": [str(resolve(lexicon))] if lexicon else []}


def audio_offset(participant_settings: dict, take: str) -> float:
    return float(participant_settings.get("audio_offset", {}).get(take, 0.0))


def align_take(
    config: dict,
    take: str,
    audio_path: str | Path,
    out_path: str | Path,
    participant_yaml: str | Path | None = None,
) -> Alignment:
    """Rule align: the take's audio aligned to its text, written as a TextGrid."""
    from vtukit.core.config import load_participant
    from vtukit.speech.lexicon import load_lexicon

    text, pronunciations = take_text(config, take)
    lexicon_path = config["align"]["lexicon"]
    lexicon = load_lexicon(resolve(lexicon_path)) if lexicon_path else {}
    offset = audio_offset(load_participant(participant_yaml), take)
    aligner = shared_aligner(config["align"]["min_score"], config["align"]["max_phone_s"])
    alignment = align_file(audio_path, text, {**lexicon, **pronunciations}, aligner, offset)
    write_alignment(out_path, alignment)
    return alignment


# ---------------------------------------------------------------- command line


def add_cli(subparsers: argparse._SubParsersAction) -> None:
    """Register `align AUDIO [--text TEXT] --out FILE [--lexicon FILE] [--offset S]`."""
    cmd = subparsers.add_parser(
        "align",
        help="forced alignment of known text to speech audio -> TextGrid (without --text: "
        "phone recognition, less reliable)",
    )
    cmd.add_argument("audio", type=Path, help=f"speech audio ({', '.join(AUDIO_SUFFIXES)})")
    cmd.add_argument(
        "--text", help="what the audio says (without it: phones recognized, no words tier)"
    )
    cmd.add_argument("--out", type=Path, required=True, help="TextGrid to write (words, phones)")
    cmd.add_argument("--lexicon", type=Path, help="CMUdict-format words, asked first")
    cmd.add_argument("--config", type=Path, help="a study config for its align settings")
    cmd.add_argument(
        "--offset", type=float, default=0.0, help="audio time (s) of time 0 of the output"
    )
    cmd.set_defaults(func=_run_cli)


def _run_cli(args: argparse.Namespace) -> int:
    from vtukit.core.config import load_config
    from vtukit.speech.lexicon import load_lexicon

    if not args.text:
        return _recognize_cli(args)
    settings = load_config(args.config)["align"] if args.config else section_defaults("align")
    lexicon_path = args.lexicon or settings["lexicon"]
    lexicon = load_lexicon(lexicon_path) if lexicon_path else {}
    aligner = shared_aligner(settings["min_score"], settings["max_phone_s"])
    alignment = align_file(args.audio, args.text, lexicon, aligner, args.offset)
    write_alignment(args.out, alignment)
    phones = [p for p in alignment.phones if p[2] != SILENCE_PHONE]
    print(
        f"{args.audio}: {len(alignment.spoken_words())} words, {len(phones)} phones in "
        f"{alignment.duration:.2f} s (score {alignment.score:.1f}) -> {args.out}"
    )
    return 0


def _recognize_cli(args: argparse.Namespace) -> int:
    import sys

    from vtukit.speech.recognize import RELIABILITY_NOTE, recognize_file, spoken_phones

    print(f"warning: {args.audio}: no --text: {RELIABILITY_NOTE}", file=sys.stderr)
    recognized = recognize_file(args.audio, offset=args.offset)
    write_alignment(args.out, recognized)
    print(
        f"{args.audio}: {len(spoken_phones(recognized))} phones recognized in "
        f"{recognized.duration:.2f} s (no text: phones tier only) -> {args.out}"
    )
    return 0
