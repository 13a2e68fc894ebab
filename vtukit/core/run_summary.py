"""What a run produced and how long each stage took, from the files under results/: the one-line
summary `make demo` ends with (`vtu summary`)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from vtukit.core import paths
from vtukit.core.csvio import read_csv


@dataclass(frozen=True)
class StageTime:
    rule: str
    jobs: int
    wall_s: float  # summed over the rule's jobs (they may have run side by side)
    cpu_s: float


def stage_times(benchmarks: Path) -> list[StageTime]:
    """Per rule, from its Snakemake benchmark files (<benchmarks>/<rule>[/...].tsv), slowest
    first."""
    totals: dict[str, list[float]] = {}
    for tsv in sorted(benchmarks.rglob("*.tsv")):
        rule = tsv.relative_to(benchmarks).parts[0].removesuffix(".tsv")
        header, rows = _table(tsv)
        if not rows or "s" not in header:
            continue
        row = dict(zip(header, rows[-1], strict=False))
        total = totals.setdefault(rule, [0, 0.0, 0.0])
        total[0] += 1
        total[1] += _number(row.get("s"))
        total[2] += _number(row.get("cpu_time"))
    times = [StageTime(rule, int(n), wall, cpu) for rule, (n, wall, cpu) in totals.items()]
    return sorted(times, key=lambda t: (-t.wall_s, t.rule))


def _table(tsv: Path) -> tuple[list[str], list[list[str]]]:
    lines = [line.split("\t") for line in tsv.read_text().splitlines() if line.strip()]
    return (lines[0], lines[1:]) if lines else ([], [])


def _number(text: str | None) -> float:
    try:
        return float(text) if text not in (None, "", "NA", "-") else 0.0
    except ValueError:
        return 0.0


def products(root: Path) -> dict[str, int]:
    """How many of each product the run left under root/results."""
    results = root / paths.RESULTS
    counts = {
        "takes in 3D": len(list(results.glob("*/motion/*.xml"))),
        "VTUs": len(list(results.glob("*/vtu/*/*.xml"))),
        "speaker banks": len(list(results.glob("*/bank.xml"))),
        "merged + leave-one-out banks": len(list((results / "bank").rglob("*.xml"))),
        "synthesized tracks": len(list((results / "synth").glob("*/*/*.xml"))),
        "evaluation rows": 0,
    }
    accuracy = root / paths.ACCURACY_CSV
    if accuracy.is_file():
        counts["evaluation rows"] = len(read_csv(accuracy)[1])
    return counts


def summary(root: Path = Path(".")) -> str:
    """Two lines: what the run produced and where the report is; each stage's time."""
    made = ", ".join(f"{n} {what}" for what, n in products(root).items() if n)
    report = root / paths.REPORT_HTML
    where = f"report: {report}" if report.is_file() else "no report yet (make report)"
    times = stage_times(root / paths.BENCHMARKS)
    stages = ", ".join(f"{t.rule} {t.wall_s:.0f} s ({t.jobs})" for t in times)
    return f"run: {made or 'nothing yet'}; {where}\nstage time, summed over jobs (jobs): {stages}"
