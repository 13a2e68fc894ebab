"""Job start-up per stage: importing each rule's module in a fresh interpreter, side by side.

Every Snakemake job is a new Python process, so a module's import time is paid once per job
(the demo runs 173 jobs; 48 of them are track jobs, one per take for its three cameras).
Printed: the median over --repeats fresh interpreters of each stage's import, and its ratio to
the bare floor (numpy + cv2 + yaml, which every stage needs). A heavy import creeping into a
stage shows here as a jump in its ratio.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys

FLOOR = "numpy, cv2, yaml"
STAGES = {  # rule(s) -> the module its script imports
    "simulate_calibration, simulate_take": "vtukit.sim.simulate",
    "calibrate": "vtukit.capture.calibrate",
    "stereo": "vtukit.capture.stereo",
    "track (per take, QC summary in it)": "vtukit.capture.track, vtukit.capture.qc",
    "reconstruct": "vtukit.motion3d.reconstruct",
    "segment": "vtukit.vtu.segment",
    "speaker_bank, loso_bank, merged_bank": "vtukit.vtu.bank",
    "synth": "vtukit.synth.synthesize",
}
# what a track job imports on its first non-obvious assignment (side cameras, merged markers)
LAZY = {"track + scipy.optimize": "vtukit.capture.track, scipy.optimize"}


def import_seconds(modules: str) -> float:
    code = f"import time; t = time.perf_counter(); import {modules}; print(time.perf_counter() - t)"
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    return float(out.stdout.strip())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    targets = {"floor (" + FLOOR + ")": FLOOR, **STAGES, **LAZY}
    times: dict[str, list[float]] = {name: [] for name in targets}
    for _ in range(args.repeats):  # interleaved, so that a slow spell hits every row alike
        for name, modules in targets.items():
            times[name].append(import_seconds(modules))
    floor = statistics.median(times["floor (" + FLOOR + ")"])
    print(f"import in a fresh interpreter, median of {args.repeats}")
    print(f"  {'stage':40s} {'module':28s} {'s':>6s} {'/ floor':>8s}")
    for name, modules in targets.items():
        median = statistics.median(times[name])
        print(f"  {name:40s} {modules:28s} {median:6.3f} {median / floor:8.2f}")


if __name__ == "__main__":
    main()
