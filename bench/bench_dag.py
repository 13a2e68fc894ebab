"""Planning a large study: the project's DAG build against a trivial Snakefile of the same shape.

The study is config/study_full.yaml (the whole capture script, simulator on) with --participants
speakers. Both DAGs are built by `snakemake -n` in a fresh directory, side by side and
interleaved (--repeats): the project's Snakefile, and a generated one with the same rules,
wildcards, inputs per job and job count whose rules only `touch` (no input functions beyond
the two the shape needs, no params, resources, conda, script or benchmark). Measured per child
process (os.wait4: its own rusage): CPU seconds (user + system), peak RSS, wall time. The
per-rule job counts of the two dry runs must agree, else the trivial shape is out of date.

Targets (issue 15): project / trivial CPU <= 1.5, project CPU <= 60 s and peak RSS <= 500 MB for
50 participants. The default shape is today's: one track job per take (its cameras, QC and
3D reconstruction). `--shape per-camera` writes the trivial twin of the workflow before issue 15
(one track job per take and camera, then rules qc_take and reconstruct), to measure an older
tree given with --project.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import yaml

from vtukit.core.config import PROJECT_DIR, camera_folders, validate_config
from vtukit.evaluate.evaluate import evaluation_takes
from vtukit.speech.study import study_takes
from vtukit.synth.synthesize import synth_words, word_slug

TARGET_RATIO, TARGET_CPU_S, TARGET_RSS_MB = 1.5, 60.0, 500.0
STATS_ROW = re.compile(r"^(\w+)\s+(\d+)$")


@dataclass
class Run:
    cpu_s: float
    rss_mb: float
    wall_s: float
    jobs: dict[str, int]

    @property
    def total(self) -> int:
        return sum(self.jobs.values())


def study_config(participants: int) -> dict:
    config = yaml.safe_load((PROJECT_DIR / "config/study_full.yaml").read_text())
    config["participants"] = {f"P{i:02d}": {} for i in range(1, participants + 1)}
    config["data_dir"], config["truth_dir"] = "raw", "truth"
    for key in ("layout", "capture_script", "viseme_map"):
        config[key] = str(PROJECT_DIR / config[key])
    return config


def job_stats(text: str) -> dict[str, int]:
    """Rule -> job count from the 'Job stats' table of a dry run."""
    _, _, table = text.partition("Job stats:")
    counts = {}
    for line in table.splitlines()[3:]:
        row = STATS_ROW.match(line.strip())
        if row is None or row.group(1) == "total":
            break
        counts[row.group(1)] = int(row.group(2))
    return counts


def measure(command: list[str], workdir: Path, env: dict[str, str]) -> Run:
    """Run `command` to the end; CPU time and peak RSS of that child alone."""
    log = workdir / "dryrun.log"
    started = time.monotonic()
    with log.open("w") as out:
        child = subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT, env=env)
        _, status, usage = os.wait4(child.pid, 0)
        child.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - started
    text = log.read_text()
    if child.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({child.returncode}):\n{text[-3000:]}")
    return Run(usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024, wall, job_stats(text))


def dry_run(snakefile: Path, workdir: Path, configfile: Path | None, pythonpath: Path) -> list:
    command = [str(Path(sys.executable).with_name("snakemake")), "-s", str(snakefile)]
    command += ["--directory", str(workdir), "-n", "--cores", "1"]
    return command + (["--configfile", str(configfile)] if configfile else [])


# ------------------------------------------------------------------ the trivial twin


def trivial_snakefile(config: dict, shape: str) -> str:
    """A Snakefile of the workflow's shape for `config` whose rules do nothing."""
    participants = list(config["participants"])
    cameras = list(camera_folders(config).values())
    plan = {
        "P": participants,
        "T": study_takes(config),
        "C": cameras,
        "SIDES": cameras[1:],
        "METHODS": list(config["synth"]["methods"]),
        "WORDS": [word_slug(w) for w in synth_words(config)],
        "EVAL": {p: evaluation_takes(config, p) for p in participants},
        "PER_CAMERA": shape == "per-camera",
        # what rules segment and plots read of tracking: the take's QC folder, or (per-camera
        # shape) its summary file
        "QC_DONE": "r/{participant}/qc/{take}" + ("/summary.yaml" if shape == "per-camera" else ""),
        # what rules track and segment read of the raw study: a simulated take's folder (per-camera
        # shape), or the participant's takes folder that one render job writes
        "RAW_TAKE": "raw/{participant}/takes" + ("/{take}" if shape == "per-camera" else ""),
    }
    header = "\n".join(f"{name} = {value!r}" for name, value in plan.items())
    track = TRACK_PER_CAMERA if shape == "per-camera" else TRACK_PER_TAKE
    return f"{header}\n{TRIVIAL_RULES}\n{track}\n{SIMULATE.format(**PER_TAKE[shape])}"


# rule simulate_take(s): a job per take (per-camera shape) or per participant
PER_TAKE = {"per-camera": {"s": "", "take": "/{take}"}, "per-take": {"s": "s", "take": ""}}
SIMULATE = """
rule simulate_take{s}:
    output:
        directory("raw/{{participant}}/takes{take}"),
        directory("truth/{{participant}}/takes{take}"),
    shell:
        "touch {{output}}"
"""


TRIVIAL_RULES = r"""
BANKS = [f"{p}+merged" for p in P] + ["merged"] + ([f"loso_{p}" for p in P] if len(P) > 1 else [])
TRACKS = "r/{participant}/tracks/{take}/{camera}.csv"
QC = "r/{participant}/qc/{take}/{camera}"
CALIB = "r/{participant}/calibration/{camera}.yaml"
SYNTH = "r/synth/{bank}/{method}/{word}.xml"
EVAL_MOTION = [f"r/{p}/motion/{t}.xml" for p in P for ts in EVAL[p].values() for t in ts]
EVAL_SYNTH = expand(SYNTH, bank=BANKS, method=METHODS, word=WORDS)
EVAL_VTU = [f"r/{p}/vtu" for p in P if EVAL[p]]
# before issue 15, rule all also listed every raw take, tracks CSV and QC summary
ALL_EXTRA = [
    expand("raw/{participant}/calibration", participant=P),
    expand("raw/{participant}/participant.yaml", participant=P),
    expand("raw/{participant}/takes/{take}", participant=P, take=T),
    expand(TRACKS, participant=P, take=T, camera=C),
    expand("r/{participant}/qc/{take}/summary.yaml", participant=P, take=T),
] if PER_CAMERA else []


def bank_file(name):
    if name == "merged":
        return ["r/bank/merged.xml"]
    if name.startswith("loso_"):
        return [f"r/bank/loso/{name[5:]}.xml"]
    return [f"r/{name[:-7]}/bank.xml", "r/bank/merged.xml"]


wildcard_constraints:
    participant="[A-Za-z0-9][A-Za-z0-9_-]*",
    take="[A-Za-z0-9][A-Za-z0-9_-]*",
    camera="|".join(C),


rule all:
    default_target: True
    input:
        ALL_EXTRA,
        expand(CALIB, participant=P, camera=C),
        expand("r/{participant}/calibration/stereo_{a}_{b}.yaml", participant=P, a=C[0], b=SIDES),
        expand("r/{participant}/motion/{take}.xml", participant=P, take=T),
        expand("r/{participant}/bank.xml", participant=P),
        "r/bank/merged.xml",
        expand("r/bank/loso/{participant}.xml", participant=P),
        EVAL_SYNTH,
        "r/accuracy.csv",
        "r/summary.md",
        "r/plots/words",
        [f"r/plots/{p}/units.png" for p in P if EVAL[p]],


rule simulate_calibration:
    output:
        directory("raw/{participant}/calibration"),
        "raw/{participant}/participant.yaml",
        "truth/{participant}/cameras.yaml",
        "truth/{participant}/calibration.yaml",
        "truth/{participant}/speaker.yaml",
    shell:
        "touch {output}"


rule calibrate:
    input:
        "raw/{participant}/calibration",
    output:
        CALIB,
    shell:
        "touch {output}"


rule stereo:
    input:
        "raw/{participant}/calibration",
        "r/{participant}/calibration/{a}.yaml",
        "r/{participant}/calibration/{b}.yaml",
    output:
        "r/{participant}/calibration/stereo_{a}_{b}.yaml",
    wildcard_constraints:
        a="|".join(C),
        b="|".join(C),
    shell:
        "touch {output}"


rule segment:
    input:
        expand("r/{{participant}}/motion/{take}.xml", take=T),
        sorted(set(expand(RAW_TAKE, take=T, allow_missing=True))),
        expand(QC_DONE, take=T, allow_missing=True),
        "res/visemes.yaml",
    output:
        directory("r/{participant}/vtu"),
    shell:
        "touch {output}"


rule speaker_bank:
    input:
        "r/{participant}/vtu",
        "res/visemes.yaml",
        "res/script.yaml",
    output:
        "r/{participant}/bank.xml",
    shell:
        "touch {output}"


rule merged_bank:
    input:
        expand("r/{participant}/bank.xml", participant=P),
        "res/visemes.yaml",
        "res/script.yaml",
    output:
        "r/bank/merged.xml",
    shell:
        "touch {output}"


rule loso_bank:
    input:
        lambda w: [f"r/{p}/bank.xml" for p in P if p != w.participant],
        "res/visemes.yaml",
        "res/script.yaml",
    output:
        "r/bank/loso/{participant}.xml",
    shell:
        "touch {output}"


rule synth:
    input:
        lambda w: bank_file(w.bank),
    output:
        expand(SYNTH, method=METHODS, word=WORDS, allow_missing=True),
    wildcard_constraints:
        bank="|".join(re.escape(b) for b in BANKS),
    shell:
        "touch {output}"


rule evaluate:
    input:
        EVAL_SYNTH,
        EVAL_MOTION,
        EVAL_VTU,
    output:
        "r/accuracy.csv",
        "r/accuracy.json",
        "r/summary.md",
        "r/summary.csv",
        "r/overview.rst",
    shell:
        "touch {output}"


rule plots:
    input:
        "r/{participant}/bank.xml",
        expand(QC_DONE, take=T, allow_missing=True),
        expand(CALIB, camera=C, allow_missing=True),
    output:
        "r/plots/{participant}/qc.png",
        "r/plots/{participant}/units.png",
    shell:
        "touch {output}"


rule word_plots:
    input:
        EVAL_SYNTH,
        EVAL_MOTION,
        EVAL_VTU,
        "r/accuracy.csv",
    output:
        directory("r/plots/words"),
    shell:
        "touch {output}"
"""

TRACK_PER_TAKE = r"""
rule track:
    input:
        RAW_TAKE,
        expand(CALIB, camera=C, allow_missing=True),
        "raw/{participant}/participant.yaml",
        "res/markers.yaml",
    output:
        directory("r/{participant}/tracks/{take}"),
        directory("r/{participant}/masks/{take}"),
        directory("r/{participant}/qc/{take}"),
        "r/{participant}/motion/{take}.xml",
    shell:
        "touch {output}"
"""

TRACK_PER_CAMERA = r"""
rule track:
    input:
        RAW_TAKE,
        CALIB,
        "raw/{participant}/participant.yaml",
        "res/markers.yaml",
    output:
        TRACKS,
        directory("r/{participant}/masks/{take}/{camera}"),
        directory(QC),
    shell:
        "touch {output}"


rule qc_take:
    input:
        expand(TRACKS, camera=C, allow_missing=True),
        expand(QC, camera=C, allow_missing=True),
    output:
        "r/{participant}/qc/{take}/summary.yaml",
        "r/{participant}/qc/{take}/summary.csv",
    shell:
        "touch {output}"


rule reconstruct:
    input:
        expand(TRACKS, camera=C, allow_missing=True),
        expand(CALIB, camera=C, allow_missing=True),
        "raw/{participant}/participant.yaml",
        "res/markers.yaml",
    output:
        "r/{participant}/motion/{take}.xml",
    shell:
        "touch {output}"
"""


def write_trivial(workdir: Path, config: dict, shape: str) -> Path:
    workdir.mkdir(parents=True, exist_ok=True)
    for name in ("markers", "visemes", "script"):
        (workdir / "res").mkdir(exist_ok=True)
        (workdir / "res" / f"{name}.yaml").write_text("{}\n")
    snakefile = workdir / "Snakefile"
    snakefile.write_text("import re\n" + trivial_snakefile(config, shape))
    return snakefile


# ------------------------------------------------------------------ main


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--participants", type=int, default=50)
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--project", type=Path, default=PROJECT_DIR, help="tree to measure")
    parser.add_argument("--shape", choices=("per-take", "per-camera"), default="per-take")
    parser.add_argument("--keep", action="store_true", help="keep the dry runs' directories")
    args = parser.parse_args()

    config = study_config(args.participants)
    checked = validate_config(yaml.safe_load(yaml.safe_dump(config)), "bench study")
    root = Path(tempfile.mkdtemp(prefix="bench_dag."))
    study = root / "study.yaml"
    study.write_text(yaml.safe_dump(config, sort_keys=False))
    env = {**os.environ, "PYTHONPATH": str(args.project.resolve())}
    runs: dict[str, list[Run]] = {"project": [], "trivial": []}
    for repeat in range(args.repeats):  # interleaved, each in a fresh directory
        order = ("project", "trivial") if repeat % 2 == 0 else ("trivial", "project")
        for name in order:
            workdir = root / f"{name}{repeat}"
            workdir.mkdir()
            if name == "project":
                command = dry_run(args.project / "Snakefile", workdir, study, args.project)
            else:
                command = dry_run(write_trivial(workdir, checked, args.shape), workdir, None, root)
            runs[name].append(measure(command, workdir, env))
            print(f"  {name} run {repeat + 1}: {runs[name][-1].cpu_s:.1f} s CPU", flush=True)
    report(args, runs)
    if args.keep:
        print(f"  dry runs kept in {root}")
    else:
        shutil.rmtree(root)


def report(args, runs: dict[str, list[Run]]) -> None:
    project, trivial = runs["project"][0], runs["trivial"][0]
    print(f"\nsnakemake -n, {args.participants} participants, {args.project} ({args.repeats} runs)")
    print(f"  {'':10s} {'jobs':>7s} {'CPU s':>8s} {'peak RSS MB':>12s} {'wall s':>8s}")
    for name, items in runs.items():
        cpu = statistics.median(r.cpu_s for r in items)
        rss = statistics.median(r.rss_mb for r in items)
        wall = statistics.median(r.wall_s for r in items)
        print(f"  {name:10s} {items[0].total:7d} {cpu:8.1f} {rss:12.0f} {wall:8.1f}")
    ratio = statistics.median(p.cpu_s / t.cpu_s for p, t in zip(*runs.values(), strict=True))
    cpu = statistics.median(r.cpu_s for r in runs["project"])
    rss = statistics.median(r.rss_mb for r in runs["project"])
    print("  jobs per rule: " + ", ".join(f"{k} {v}" for k, v in project.jobs.items()))
    if project.jobs != trivial.jobs:
        print(f"  SHAPE MISMATCH: trivial jobs per rule {trivial.jobs}")
    print(f"  project / trivial CPU: {ratio:.2f} (target <= {TARGET_RATIO})")
    print(f"  project CPU: {cpu:.1f} s (target <= {TARGET_CPU_S:.0f} s at 50 participants)")
    print(f"  project peak RSS: {rss:.0f} MB (target <= {TARGET_RSS_MB:.0f} MB)")


if __name__ == "__main__":
    main()
