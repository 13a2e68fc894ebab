"""Make the demo's speech file once (it is committed: `make demo` needs no espeak-ng).

espeak-ng (Debian package `espeak-ng`; made with 1.51, voice en-us, 175 words a minute) says
TEXT; PAD_S of silence is put before and after (espeak-ng starts speaking at once, a recording
does not), the result resampled to 16 kHz (the aligner's rate) and written as mono 16-bit FLAC.
config/config.yaml synthesizes it from every bank (synth.audio, with its text).

    PYTHONPATH=$PWD .venv/bin/python scripts/make_demo_audio.py [--text "map wash"] [--out F]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import soundfile

from vtukit.sim.speech import espeak_available, speak
from vtukit.speech.align import SAMPLE_RATE, to_model_rate

TEXT = "map wash"
OUT = Path("config/audio/map_wash.flac")
PAD_S = 0.25


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--text", default=TEXT, help=f"what to say (default {TEXT!r})")
    parser.add_argument("--out", type=Path, default=OUT, help=f"FLAC to write (default {OUT})")
    args = parser.parse_args()
    if not espeak_available():
        raise SystemExit("espeak-ng is not installed (tests/install_test_tools.sh)")
    samples, rate = speak(args.text)
    pad = np.zeros(round(PAD_S * SAMPLE_RATE), np.float32)
    speech = np.concatenate([pad, to_model_rate(samples, rate), pad])
    args.out.parent.mkdir(parents=True, exist_ok=True)
    soundfile.write(args.out, speech, SAMPLE_RATE, subtype="PCM_16")
    info = soundfile.info(args.out)
    print(f"{args.out}: {args.text!r}, {info.duration:.2f} s, {args.out.stat().st_size} bytes")


if __name__ == "__main__":
    main()
