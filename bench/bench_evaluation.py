"""Issue 13's bars under both of the simulator's coarticulation models, side by side.

For each model (config simulate.coarticulation) a study like the demo's (participants P01, P02:
leave-one-speaker-out needs two; the demo's direct words and the capture-script takes that cover
them, `--words` / `--repeats` for fewer) is simulated and run through the workflow up to rule
evaluate, in a temporary directory (snakemake --cores 2, under nice). Printed from each run's
results/reports/summary.csv (means over participants and recordings):

- VTU accuracy (thesis metric, 100 % - mean distance in % of range of motion) per evaluation
  word with the speaker's own bank (bar >= 95 %) and the leave-one-speaker-out bank (>= 90 %);
- the VTU method's DTW error against the best static baseline (linear, cosine, Cohen-Massaro:
  the lowest DTW error of the three on that word and bank; bar: VTU >= 30 % lower);
- the noise floor beside them: the same metrics between two direct recordings of the word by
  the same speaker (only for words recorded more than once).

Heavy: it renders a whole study per model (the demo's: ~10-15 CPU minutes each; with
`--words map wash --repeats 2` 9 min wall each on a loaded 2-core machine). A smaller study is
not the demo: the evaluated recordings are themselves in the speaker's bank (and the other
speaker's recordings of the same word in the leave-one-out bank), and with fewer script takes
they make up a larger share of its units, so the figures rise. Compare the models within one
run, not runs with different words.
"""

from __future__ import annotations

import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

from vtukit.core import paths
from vtukit.core.config import PROJECT_DIR

MODELS = ("dominance", "ohman")
BASELINES = ("linear", "cosine", "cohen-massaro")
OWN_BAR, LOSO_BAR, DTW_BAR = 95.0, 90.0, 30.0


def snakemake_bin() -> str:
    venv = PROJECT_DIR / ".venv" / "bin" / "snakemake"
    return str(venv) if venv.exists() else "snakemake"


def study_config(model: str, words: list[str] | None, repeats: int | None) -> dict:
    """The demo config with the model, and optionally fewer direct words / other repeats."""
    config = yaml.safe_load((PROJECT_DIR / "config" / "config.yaml").read_text())
    simulate = config["simulate"]
    simulate["coarticulation"] = model
    direct = simulate["direct_words"]
    if words:
        known = {entry["word"]: entry for entry in direct}
        direct = [known.get(word, {"word": word}) for word in words]
    if repeats:
        direct = [{**entry, "repeats": repeats} for entry in direct]
    simulate["direct_words"] = direct
    return config


def run_study(workdir: Path, config: dict, cores: int) -> float:
    """Simulate and evaluate the study in workdir; returns the wall time (s)."""
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    command = [
        "nice", "-n", "10", snakemake_bin(), "-s", str(PROJECT_DIR / "Snakefile"),
        "--directory", str(workdir), "--configfile", str(workdir / "config.yaml"),
        "--cores", str(cores), "--rerun-incomplete", paths.SUMMARY_CSV,
    ]  # fmt: skip
    env = {**os.environ, "PYTHONPATH": str(PROJECT_DIR)}
    start = time.perf_counter()
    result = subprocess.run(command, capture_output=True, text=True, env=env)
    if result.returncode != 0:
        sys.exit(
            f"snakemake failed in {workdir}:\n{result.stdout[-3000:]}\n{result.stderr[-5000:]}"
        )
    return time.perf_counter() - start


def read_summary(path: Path) -> dict[tuple[str, str, str], dict]:
    """{(word, role, method): summary line, numbers as floats (nan for n/a)}."""
    with path.open(newline="") as handle:
        lines = list(csv.DictReader(handle))
    out = {}
    for line in lines:
        numbers = {k: _float(v) for k, v in line.items() if k not in ("word", "role", "method")}
        out[(line["word"], line["role"], line["method"])] = {**line, **numbers}
    return out


def _float(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        return float("nan")


def best_baseline(summary: dict, word: str, role: str) -> tuple[str, float]:
    found = [(summary[(word, role, m)]["dtw_error_pct"], m) for m in BASELINES
             if (word, role, m) in summary]  # fmt: skip
    dtw, method = min(found)
    return method, dtw


def verdict(met: bool) -> str:
    return "met" if met else "MISSED"


def accuracy_table(results: dict[str, dict], words: list[str]) -> list[str]:
    lines = ["VTU accuracy, thesis metric (%): own bank >= 95, leave-one-speaker-out >= 90",
             f"  {'word':30s} {'bank':5s}" + "".join(f" | {m:>9s} {'bar':6s} {'floor':>6s}"
                                                     for m in results)]  # fmt: skip
    for word in words:
        for role, bar in (("own", OWN_BAR), ("loso", LOSO_BAR)):
            cells = ""
            for summary in results.values():
                line = summary.get((word, role, "vtu"))
                if line is None:
                    cells += f" | {'n/a':>9s} {'':6s} {'':>6s}"
                    continue
                floor = 100.0 - line["floor_thesis_error_pct"]
                accuracy = line["accuracy_pct"]
                cells += f" | {accuracy:9.2f} {verdict(accuracy >= bar):6s} {_fmt(floor):>6s}"
            lines.append(f"  {word:30s} {role:5s}{cells}")
    return lines


def dtw_table(results: dict[str, dict], words: list[str]) -> list[str]:
    lines = ["VTU DTW error vs the best static baseline (% of range of motion): >= 30 % lower",
             f"  {'word':30s} {'bank':6s}" + "".join(
                 f" | {m:>9s}: {'vtu':>5s} {'baseline':>13s} {'dtw':>5s} {'lower':>6s} {'bar':6s}"
                 f" {'floor':>5s}"
                 for m in results)]  # fmt: skip
    for word in words:
        for role in ("own", "merged", "loso"):
            cells = ""
            for model, summary in results.items():
                line = summary.get((word, role, "vtu"))
                if line is None:
                    cells += f" | {model:>9s}: n/a"
                    continue
                method, base = best_baseline(summary, word, role)
                lower = 100.0 * (1.0 - line["dtw_error_pct"] / base)
                cells += (f" | {'':9s}  {line['dtw_error_pct']:5.2f} {method:>13s} {base:5.2f}"
                          f" {lower:5.1f}% {verdict(lower >= DTW_BAR):6s}"
                          f" {_fmt(line['floor_dtw_error_pct']):>5s}")  # fmt: skip
            lines.append(f"  {word:30s} {role:6s}{cells}")
    return lines


def _fmt(value: float) -> str:
    return "n/a" if value != value else f"{value:.2f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--models", nargs="+", choices=MODELS, default=list(MODELS))
    parser.add_argument("--words", nargs="+", help="direct words (default: the demo's)")
    parser.add_argument("--repeats", type=int, help="recordings of every direct word")
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument("--keep", type=Path, help="run here and keep the studies")
    args = parser.parse_args()
    root = args.keep or Path(tempfile.mkdtemp(prefix="bench_evaluation_"))
    results, words = {}, []
    try:
        for model in args.models:
            config = study_config(model, args.words, args.repeats)
            words = [entry["word"] for entry in config["simulate"]["direct_words"]]
            wall = run_study(root / model, config, args.cores)
            results[model] = read_summary(root / model / paths.SUMMARY_CSV)
            print(f"{model}: simulated and evaluated in {wall / 60:.1f} min ({root / model})")
    finally:
        if args.keep is None:
            shutil.rmtree(root, ignore_errors=True)
    plan = ", ".join(f"{e['word']} x{e.get('repeats', 1)}"
                     for e in config["simulate"]["direct_words"])  # fmt: skip
    print(
        f"participants {', '.join(config['participants'])}; direct words {plan}; "
        f"script takes: {config['simulate']['script_takes']}; floor: two recordings, same speaker"
    )
    print("\n".join(accuracy_table(results, words)))
    print("\n".join(dtw_table(results, words)))


if __name__ == "__main__":
    main()
