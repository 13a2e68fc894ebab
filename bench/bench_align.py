"""Forced alignment (vtukit.speech.align) and phone recognition without text
(vtukit.speech.recognize) on espeak-ng speech: boundary error, recognition accuracy, speed.

Boundary error: each word is spoken alone by espeak-ng and the words are joined by pauses of
known length (vtukit.sim.speech.words_with_pauses), so every word's true start and end is known
to the sample; the error is aligned minus true, over every word start and end.
Recognition accuracy: phone error rate (edit distance to the CMUdict phones of the text, stress
removed, over their count) and viseme error rate (the same after the demo bank's viseme map,
config/visemes/thesis20.yaml, repeats merged), pooled over the held-out RECOGNITION_SET (the
recognizer's language weight was tuned on RECOGNITION_TUNING only).
Speed: a 10 s clip of four connected sentences, aligned by a model loaded beforehand, on one core.

    PYTHONPATH=$PWD .venv/bin/python bench/bench_align.py [--repeats 3] [--word-lm]
"""

from __future__ import annotations

import argparse
import os
import re
import time

import numpy as np

from vtukit.core.config import PROJECT_DIR
from vtukit.sim.speech import espeak_available, speak, words_with_pauses
from vtukit.speech.align import SAMPLE_RATE, Aligner, AlignmentError, decode, model_pcm
from vtukit.speech.capture_script import cmudict_phones
from vtukit.speech.recognize import (
    PhoneRecognizer,
    phone_errors,
    spoken_phones,
    viseme_errors,
)
from vtukit.speech.visemes import load_map

WORD_SETS = [
    ("school five mouth", [0.25, 0.4]),
    ("map wash back cab rat", [0.2, 0.3, 0.15, 0.5]),
    ("please bring the red book", [0.3, 0.2, 0.35, 0.25]),
    ("peter piper picked pickled peppers", [0.2, 0.2, 0.3, 0.4]),
    ("we were away a year ago", [0.3, 0.2, 0.2, 0.3, 0.25]),
    ("she sells sea shells", [0.4, 0.15, 0.3]),
    ("vision thought judge yes", [0.25, 0.35, 0.2]),
]
SENTENCES = [
    "the quick brown fox jumps over the lazy dog",
    "she sells sea shells by the sea shore",
    "please bring me the red book from the table",
    "peter piper picked a peck of pickled peppers",
    "how much wood would a woodchuck chuck",
    "we were away a year ago",
]

RECOGNITION_TUNING = [
    "school five mouth",
    "map wash back cab rat",
    "please bring the red book",
    "she sells sea shells",
    "vision thought judge yes",
    "the quick brown fox jumps over the lazy dog",
    "how much wood would a woodchuck chuck",
]
RECOGNITION_SET = [
    "map",
    "wash",
    "beef",
    "shoot",
    "father",
    "measure",
    "open the window",
    "good morning everyone",
    "we were away a year ago",
    "peter piper picked a peck of pickled peppers",
    "the boy ate five big apples",
    "my mother moved to maine",
    "fish and chips for lunch",
    "ring the bell twice",
    "do you hear the thunder",
    "a cup of hot coffee",
]
VISEME_MAP = PROJECT_DIR / "config/visemes/thesis20.yaml"


def recognition_errors(phones_heard, texts) -> dict[str, float]:
    """Phone and viseme error rates pooled over `texts` (total edits over total reference
    length), the median per utterance, and, for scale, the viseme error rate against the
    right phones in a random order (same length and phones: what chance would score).
    `phones_heard(samples, rate)` -> the recognized phones."""
    vmap = load_map(VISEME_MAP)
    phones, visemes, wrong = np.zeros(2), np.zeros(2), np.zeros(2)
    per_utterance = []
    for k, text in enumerate(texts):
        reference = [p for word in text.split() for p in cmudict_phones(word)]
        shuffled = list(np.random.default_rng(k).permutation(reference))
        found = phones_heard(*speak(text))
        phones += phone_errors(found, reference)
        found_visemes = viseme_errors(vmap, found, reference)
        visemes += found_visemes
        per_utterance.append(found_visemes[0] / found_visemes[1])
        wrong += viseme_errors(vmap, found, shuffled)
    return {
        "phone": phones[0] / phones[1],
        "viseme": visemes[0] / visemes[1],
        "median viseme": float(np.median(per_utterance)),
        "shuffled viseme": wrong[0] / wrong[1],
    }


class WordsThenAlignment:
    """For comparison only (--word-lm; not what vtukit does): PocketSphinx's word recognizer
    with its en-US language model, then forced alignment of the words it heard."""

    def __init__(self, aligner: Aligner) -> None:
        from pocketsphinx import Decoder

        self.decoder = Decoder(samprate=SAMPLE_RATE, loglevel="FATAL", dither=False)
        self.aligner = aligner
        self.failed = 0

    def phones(self, samples: np.ndarray, rate: int) -> list[str]:
        decoder = self.decoder
        decoder.reinit_feat()
        decode(decoder, model_pcm(samples, rate))
        hyp = decoder.hyp().hypstr if decoder.hyp() else ""
        words = [re.sub(r"\(\d+\)$", "", w) for w in hyp.split() if w[0] not in "<[+"]
        try:
            return spoken_phones(self.aligner.align(samples, rate, words)) if words else []
        except AlignmentError:  # the words' dictionary phones, untimed
            self.failed += 1
            return [p for w in words for p in cmudict_phones(w) or []]


def boundary_errors(aligner: Aligner, noise: float) -> tuple[np.ndarray, np.ndarray]:
    """(start errors, end errors) in seconds over every word of WORD_SETS, with Gaussian noise
    of standard deviation `noise` (full scale 1) added."""
    starts, ends = [], []
    for text, pauses in WORD_SETS:
        words = text.split()
        samples, rate, truth = words_with_pauses(words, pauses)
        samples = samples + np.random.default_rng(1).normal(0, noise, samples.size)
        found = [w for w in aligner.align(samples, rate, words).words if w[2]]
        assert [w[2] for w in found] == words, (text, found)
        starts += [f[0] - t[0] for f, t in zip(found, truth, strict=True)]
        ends += [f[1] - t[1] for f, t in zip(found, truth, strict=True)]
    return np.array(starts), np.array(ends)


def ten_second_clip() -> tuple[np.ndarray, int, str]:
    """The first four sentences (espeak-ng, 200 words a minute), equal pauses between them,
    10.0 s in all."""
    spoken = [speak(sentence, words_per_minute=200) for sentence in SENTENCES[:4]]
    rate = spoken[0][1]
    pause = (10.0 * rate - sum(len(s) for s, _ in spoken)) / (len(spoken) - 1)
    assert pause > 0, "the sentences are longer than 10 s"
    pieces = []
    for k, (samples, _) in enumerate(spoken):
        if k:
            pieces.append(np.zeros(round(pause * k) - round(pause * (k - 1)), np.float32))
        pieces.append(samples)
    return np.concatenate(pieces), rate, " ".join(SENTENCES[:4])


def print_rates(name: str, phones_heard, texts) -> None:
    rates = recognition_errors(phones_heard, texts)
    print(
        f"{name} ({len(texts)} utterances): phone error rate {rates['phone']:.0%}, viseme error "
        f"rate {rates['viseme']:.0%} (median per utterance {rates['median viseme']:.0%}; "
        f"against the right phones shuffled {rates['shuffled viseme']:.0%})"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="timed runs of the 10 s clip")
    parser.add_argument(
        "--word-lm", action="store_true", help="also: word recognition + alignment (slower)"
    )
    args = parser.parse_args()
    if not espeak_available():
        raise SystemExit("espeak-ng is not installed (tests/install_test_tools.sh)")
    os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})  # one core
    started = time.perf_counter()
    aligner = Aligner()
    load = time.perf_counter() - started

    for noise, name in ((0.0, "clean"), (0.005, "noise at -46 dBFS")):
        starts, ends = boundary_errors(aligner, noise)
        both = np.abs(np.concatenate([starts, ends])) * 1000
        print(
            f"{name}: {len(starts)} words in {len(WORD_SETS)} utterances, {both.size} boundaries;"
            f" |aligned - true| median {np.median(both):.0f} ms, p90 "
            f"{np.percentile(both, 90):.0f} ms, max {both.max():.0f} ms; signed mean: starts "
            f"{1000 * starts.mean():+.0f} ms, ends {1000 * ends.mean():+.0f} ms"
        )

    started = time.perf_counter()
    recognizer = PhoneRecognizer()
    recognizer_load = time.perf_counter() - started

    def phone_loop(samples, rate):
        return spoken_phones(recognizer.recognize(samples, rate))

    for name, texts in (("held out", RECOGNITION_SET), ("tuning", RECOGNITION_TUNING)):
        print_rates(f"phone recognition without text, {name}", phone_loop, texts)
    if args.word_lm:
        words = WordsThenAlignment(aligner)
        started = time.perf_counter()
        print_rates(
            "comparison: word recognizer + alignment, held out", words.phones, RECOGNITION_SET
        )
        print(f"  ({time.perf_counter() - started:.1f} s; {words.failed} not aligned)")

    samples, rate, text = ten_second_clip()
    duration = len(samples) / rate
    times = []
    for _ in range(args.repeats):
        started = time.perf_counter()
        alignment = aligner.align(samples, rate, text)
        times.append(time.perf_counter() - started)
    assert alignment.spoken_words() == text.split()
    best = min(times)
    recognized = []
    for _ in range(args.repeats):
        started = time.perf_counter()
        recognizer.recognize(samples, rate)
        recognized.append(time.perf_counter() - started)
    print(f"model load: {load:.2f} s, recognizer {recognizer_load:.2f} s (once per process)")
    print(
        f"{duration:.1f} s clip, {len(text.split())} words: aligned in {best:.2f} s "
        f"(best of {args.repeats}; median {np.median(times):.2f} s) on one core; "
        f"target 2 s: ratio {best / 2.0:.2f}; real-time factor {best / duration:.3f}"
    )
    print(
        f"{duration:.1f} s clip: phones recognized (no text) in {min(recognized):.2f} s (best of "
        f"{args.repeats}; median {np.median(recognized):.2f} s); ratio to alignment "
        f"{min(recognized) / best:.2f}"
    )


if __name__ == "__main__":
    main()
