"""Synthesis speed: words per second per method from a loaded bank, and `vtu synth` cold start.

Printed: for each method, the median over interleaved rounds of words per CPU second of
`synthesize` (front end, timing, track, provenance; the bank already read and prepared) and of
synthesize + the XML document (built and validated, not written), each against the issue's
target of 1000 words/s; then the wall and CPU time of `python -m vtukit.cli synth WORD --bank
BANK --out F` in a fresh interpreter (median of --repeats), against the 1.5 s target. "vtu, no
cache" clears the cache of joint solves (one per timing layout) before every word, as for text
never synthesized before. The bank is results/bank/merged.xml when the demo has run, else the
committed test bank (map, wash).
"""

from __future__ import annotations

import argparse
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from lxml import etree

from vtukit.core.config import PROJECT_DIR
from vtukit.core.motionxml import validate
from vtukit.synth.baselines import METHODS
from vtukit.synth.concat import _correction
from vtukit.synth.frontend import from_text, map_for_bank
from vtukit.synth.synthesize import load_chain, synthesis_element, synthesize

DEMO_BANK = PROJECT_DIR / "results/bank/merged.xml"
TEST_BANK = PROJECT_DIR / "tests/data/synth/P01_map_wash.xml"
DEMO_WORDS = ["map", "wash", "antidisestablishmentarianism"]
TARGET_WORDS_PER_S, TARGET_COLD_S = 1000.0, 1.5


def words_per_second(run, words: list[str], seconds: float) -> float:
    """Words per CPU second of this process (steadier than wall time on a shared machine)."""
    count, start = 0, time.process_time()
    while time.process_time() - start < seconds:
        for word in words:
            run(word)
        count += len(words)
    return count / (time.process_time() - start)


def interleaved_rates(runs: dict, words: list[str], seconds: float, rounds: int) -> dict:
    """Median words/s of each run over `rounds` rounds that take turns, so that a burst of load
    from elsewhere on the machine hits every run alike instead of one."""
    rates: dict = {name: [] for name in runs}
    for _ in range(rounds):
        for name, run in runs.items():
            rates[name].append(words_per_second(run, words, seconds / rounds))
    return {name: statistics.median(values) for name, values in rates.items()}


def cold_start(bank: Path, word: str, repeats: int) -> tuple[float, float]:
    """Median wall and CPU (user + system) seconds of one `vtu synth` process."""
    walls, cpus = [], []
    with tempfile.TemporaryDirectory() as tmp:
        command = [sys.executable, "-m", "vtukit.cli", "synth", word, "--bank", str(bank)]
        for k in range(repeats):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            start = time.perf_counter()
            subprocess.run([*command, "--out", f"{tmp}/{k}.xml"], check=True, capture_output=True)
            walls.append(time.perf_counter() - start)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return statistics.median(walls), statistics.median(cpus)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bank", type=Path, default=DEMO_BANK if DEMO_BANK.exists() else TEST_BANK)
    parser.add_argument("--words", nargs="+")
    parser.add_argument("--seconds", type=float, default=1.0, help="per method and measure")
    parser.add_argument("--rounds", type=int, default=5, help="interleaved rounds (median)")
    parser.add_argument("--repeats", type=int, default=5, help="cold starts")
    args = parser.parse_args()
    words = args.words or (DEMO_WORDS if args.bank == DEMO_BANK else ["map", "wash"])
    chain = load_chain([args.bank])
    vmap = map_for_bank(chain.primary.map_name, None, str(args.bank))
    print(f"bank {args.bank}, words {' '.join(words)}")
    print(f"  {'method':14s} {'words/s':>9s} {'/ 1000':>7s} {'+ XML':>9s} {'/ 1000':>7s}")
    runs = {}
    for method in (*METHODS, "vtu, no cache"):
        name = method.split(",")[0]

        def run(word: str, method: str = name, cached: bool = "," not in method):
            if not cached:  # a timing layout never seen: the joint solve is built afresh
                _correction.cache_clear()
            return synthesize(from_text(word, vmap), chain, method)

        def run_xml(word: str, run=run):
            document = etree.ElementTree(synthesis_element(run(word)))
            validate(document, "vtu")

        runs[method], runs[method, "xml"] = run, run_xml
    rates = interleaved_rates(runs, words, args.seconds * len(runs), args.rounds)
    target = TARGET_WORDS_PER_S
    for method in (*METHODS, "vtu, no cache"):
        bare, xml = rates[method], rates[method, "xml"]
        print(f"  {method:14s} {bare:9.0f} {bare / target:7.2f} {xml:9.0f} {xml / target:7.2f}")
    wall, cpu = cold_start(args.bank, words[0], args.repeats)
    print(f"vtu synth {words[0]!r} cold start, median of {args.repeats}:")
    print(f"  wall {wall:.3f} s ({wall / TARGET_COLD_S:.2f} of the {TARGET_COLD_S} s target)")
    print(
        f"  CPU  {cpu:.3f} s ({cpu / TARGET_COLD_S:.2f}; wall on a shared machine includes waiting)"
    )


if __name__ == "__main__":
    main()
