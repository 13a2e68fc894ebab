"""Speech with known timing, for testing alignment: espeak-ng (Debian package `espeak-ng`)
speaks each word on its own; the words are joined with pauses of known length, so every word's
start and end in the result is known to the sample (the first and last non-zero sample of its
clip: espeak-ng writes exact zeros around a word)."""

from __future__ import annotations

import io
import shutil
import subprocess
from collections.abc import Sequence

import numpy as np

ESPEAK = "espeak-ng"


def espeak_available() -> bool:
    return shutil.which(ESPEAK) is not None


def speak(text: str, voice: str = "en-us", words_per_minute: int = 175) -> tuple[np.ndarray, int]:
    """(mono float samples, rate) of espeak-ng saying `text`."""
    import soundfile

    result = subprocess.run(
        [ESPEAK, "-v", voice, "-s", str(words_per_minute), "--stdout", text],
        capture_output=True,
        check=True,
    )
    samples, rate = soundfile.read(io.BytesIO(result.stdout), dtype="float32")
    return samples, rate


def words_with_pauses(
    words: Sequence[str],
    pauses_s: Sequence[float],
    lead_s: float = 0.3,
    tail_s: float = 0.3,
    voice: str = "en-us",
) -> tuple[np.ndarray, int, list[tuple[float, float, str]]]:
    """Each word spoken alone, trimmed to its sound, joined by pauses[k] seconds of silence
    (one fewer than the words); returns samples, rate and the true (start, end, word) in s."""
    if len(pauses_s) != len(words) - 1:
        raise ValueError(f"{len(words)} words need {len(words) - 1} pauses, got {len(pauses_s)}")
    pieces, truth, rate, cursor = [], [], 0, 0
    for k, word in enumerate(words):
        samples, rate = speak(word, voice)
        sound = np.flatnonzero(samples)
        clip = samples[sound[0] : sound[-1] + 1]
        gap = lead_s if k == 0 else pauses_s[k - 1]
        pieces += [np.zeros(round(gap * rate), np.float32), clip]
        cursor += round(gap * rate)
        truth.append((cursor / rate, (cursor + len(clip)) / rate, word))
        cursor += len(clip)
    pieces.append(np.zeros(round(tail_s * rate), np.float32))
    return np.concatenate(pieces), rate, truth
