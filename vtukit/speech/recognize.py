"""Phone recognition without text: ARPAbet phones with their times from speech audio alone.

PocketSphinx's phone loop (allphone search) with the phonetic language model its en-US model
ships (`en-us-phone.lm.bin`), context-independent phones, language weight RECOGNITION_LW. The
audio goes through the same preparation as forced alignment (vtukit.speech.align: mono, 16 kHz,
0.3 s padding, the seeded -61 dBFS noise floor), so results are byte-identical between runs.

It is much less reliable than forced alignment of known text: on espeak-ng speech about half of
the phones are wrong, and over 40 % of the visemes they map to (bench/bench_align.py measures
both; RELIABILITY_NOTE states the numbers). Use it only when the words said are not known.
Each clip starts from the model's initial cepstral mean (reinit_feat), so its phones never depend
on the clips recognized before it in the process.

Accuracy measures (shared by the benchmark and the tests): `phone_error_rate` = edit distance
between the recognized phones and the CMUdict phones of the spoken text (stress removed, silence
dropped) over the reference length; `viseme_error_rate` = the same after mapping both through a
viseme map (repeats merged, silence dropped): what an animation sees.

From other stages: `recognize_file(path)` or `shared_recognizer().recognize(samples, rate)` ->
an Alignment with no words (`.phones` tiles [0, duration]; `.tiers()` gives only "phones").
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from vtukit.speech.align import (
    SAMPLE_RATE,
    SILENCE_PHONE,
    Alignment,
    AlignmentError,
    AudioError,
    _is_filler,
    _seconds,
    _tile,
    decode,
    delayed,
    model_pcm,
    read_audio,
)
from vtukit.speech.visemes import VisemeMap, normalise_phone

PHONE_LM = "en-us-phone.lm.bin"
# language weight of the phone bigram model; on the 7 tuning utterances of bench/bench_align.py
# the phone error rate was 55 % at 1.5, 52 % at 2, 50 % at 3, 54 % at 4 (beams, pip, wip moved
# it by at most a point; context-dependent phones: 61 % and over 30x slower; no noise floor: 64 %)
RECOGNITION_LW = 3.0
# measured by bench/bench_align.py on its held-out espeak-ng utterances (not the tuning ones)
MEASURED_PER = 0.51
MEASURED_VER = 0.44
RELIABILITY_NOTE = (
    f"phones recognized without the text are much less reliable than forced alignment of "
    f"known text: on espeak-ng speech {MEASURED_PER:.0%} of the phones and {MEASURED_VER:.0%} "
    "of the visemes were wrong (bench/bench_align.py); give the words said for alignment"
)


class PhoneRecognizer:
    """The acoustic model and phone loop, loaded once; `recognize` as many clips as needed."""

    def __init__(self) -> None:
        from pocketsphinx import Decoder, get_model_path

        phone_lm = Path(get_model_path()) / "en-us" / PHONE_LM
        if not phone_lm.is_file():
            raise AlignmentError(f"{phone_lm}: PocketSphinx's phonetic language model is missing")
        self._decoder = Decoder(
            samprate=SAMPLE_RATE, lm=None, allphone=str(phone_lm), allphone_ci=True,
            lw=RECOGNITION_LW, loglevel="FATAL", dither=False,
        )  # fmt: skip

    def recognize(self, samples: np.ndarray, rate: int, source: str = "audio") -> Alignment:
        """Phones of mono `samples` at `rate` Hz; `source` names the audio in errors."""
        duration = len(samples) / rate
        if duration < 0.1:
            raise AlignmentError(f"{source}: the audio is {duration:.3f} s long, too short")
        decoder = self._decoder
        decoder.reinit_feat()  # live CMN from its prior: the phones never depend on earlier clips
        decode(decoder, model_pcm(samples, rate))
        spans, score, frames = [], 0, 0
        for seg in decoder.seg():
            length = seg.end_frame - seg.start_frame + 1
            label = SILENCE_PHONE if _is_filler(seg.word) else normalise_phone(seg.word)
            spans.append((*_seconds(seg.start_frame, length, duration), label))
            if label != SILENCE_PHONE:
                score, frames = score + seg.ascore, frames + length
        phones = _tile([s for s in spans if s[2] != SILENCE_PHONE], duration, SILENCE_PHONE)
        if all(label == SILENCE_PHONE for _, _, label in phones):
            raise AlignmentError(f"{source}: no speech recognized in the audio")
        return Alignment(duration, (), tuple(phones), score / max(frames, 1))


@functools.cache
def shared_recognizer() -> PhoneRecognizer:
    """One recognizer per process (the model loads once)."""
    return PhoneRecognizer()


def recognize_file(
    audio_path: str | Path, recognizer: PhoneRecognizer | None = None, offset: float = 0.0
) -> Alignment:
    """Phones of an audio file; `offset` (s) as in vtukit.speech.align.align_file."""
    samples, rate = read_audio(audio_path)
    lead = round(max(offset, 0.0) * rate)
    if lead >= len(samples):
        raise AudioError(f"{audio_path}: audio offset {offset} s is past the end of the audio")
    recognizer = recognizer or shared_recognizer()
    recognized = recognizer.recognize(samples[lead:], rate, source=str(audio_path))
    return delayed(recognized, -offset) if offset < 0 else recognized


# ---------------------------------------------------------------- accuracy


def edit_distance(found: Sequence, reference: Sequence) -> int:
    """Levenshtein distance (substitutions, insertions, deletions all cost 1)."""
    previous = list(range(len(reference) + 1))
    for i, item in enumerate(found, 1):
        current = [i]
        for j, wanted in enumerate(reference, 1):
            current.append(
                min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (item != wanted))
            )
        previous = current
    return previous[-1]


def spoken_phones(alignment: Alignment) -> list[str]:
    return [label for _, _, label in alignment.phones if label != SILENCE_PHONE]


def phone_errors(found: Sequence[str], reference: Sequence[str]) -> tuple[int, int]:
    """(edit distance, reference length) of the phones, stress and silence removed from both."""
    found, reference = _plain(found), _plain(reference)
    return edit_distance(found, reference), len(reference)


def viseme_errors(
    vmap: VisemeMap, found: Sequence[str], reference: Sequence[str]
) -> tuple[int, int]:
    """(edit distance, reference length) of the viseme sequences (repeats merged, silence
    dropped)."""
    found_v, reference_v = _visemes(vmap, found), _visemes(vmap, reference)
    return edit_distance(found_v, reference_v), len(reference_v)


def phone_error_rate(found: Sequence[str], reference: Sequence[str]) -> float:
    edits, length = phone_errors(found, reference)
    return edits / max(length, 1)


def viseme_error_rate(vmap: VisemeMap, found: Sequence[str], reference: Sequence[str]) -> float:
    edits, length = viseme_errors(vmap, found, reference)
    return edits / max(length, 1)


def _plain(phones: Sequence[str]) -> list[str]:
    plain = [normalise_phone(p) for p in phones]
    return [p for p in plain if p and p.lower() != SILENCE_PHONE]


def _visemes(vmap: VisemeMap, phones: Sequence[str]) -> list[int]:
    spoken = [v for v in vmap.sequence(_plain(phones)) if v != vmap.silence]
    return [v for k, v in enumerate(spoken) if k == 0 or spoken[k - 1] != v]
