# Shared definitions: study plan from config, paths, wildcard constraints.
import sys
from pathlib import Path

sys.path.insert(0, str(Path(workflow.basedir)))

from vtukit.core import paths
from vtukit.core.paths import path
from vtukit.core.config import ID_PATTERN, camera_folders, resolve
from vtukit.speech.study import participant_takes, raw_take_pattern
from vtukit.intake import check as raw_check  # not `report`: Snakemake's report()
from vtukit.capture.track import track_settings
from vtukit.motion3d.reconstruct import motion_targets
from vtukit.vtu.bank import bank_targets
from vtukit.evaluate.evaluate import evaluation_targets

DATA = config["data_dir"]
TRUTH = config["truth_dir"]
PARTICIPANTS = list(config["participants"])
CAMERAS = list(camera_folders(config).values())
TAKES = {p: participant_takes(config, p) for p in PARTICIPANTS}
# DAG-time values computed once per participant, not per job (a 50-speaker study has 9 000 takes)
TRACK_SETTINGS = {p: track_settings(config, p) for p in PARTICIPANTS}


wildcard_constraints:
    participant=ID_PATTERN,
    take=ID_PATTERN,
    camera="|".join(CAMERAS),


ENV = "../envs/vtu.yaml"


def resource(key_path):
    """A config resource file (layout, viseme map, capture script) as an input: editing it
    reruns the jobs that read it."""
    return str(resolve(key_path))


def overview_page():
    """Front page of `snakemake --report`: the evaluation's overview once written, else the
    static introduction."""
    overview = Path(paths.OVERVIEW_RST).resolve()
    return str(overview) if overview.is_file() else "workflow/report/workflow.rst"


def log_path(rule_name, *parts):
    return str(Path(paths.LOGS, rule_name, *parts)) + ".log"


def bench_path(rule_name, *parts):
    return str(Path(paths.BENCHMARKS, rule_name, *parts)) + ".tsv"


# a rule's input for the take it reads (simulated: the participant's takes folder)
RAW_TAKE = raw_take_pattern(config)


def simulated_outputs():
    if not config["simulate"]["enabled"]:
        return []
    outputs = []
    for p in PARTICIPANTS:
        outputs += [f"{DATA}/{p}/calibration", f"{DATA}/{p}/participant.yaml"]
        outputs += [f"{DATA}/{p}/takes"]
    return outputs


def calibration_outputs():
    return expand(paths.CALIBRATION, participant=PARTICIPANTS, camera=CAMERAS)


def per_camera(pattern):
    """`pattern` for every camera, its other wildcards kept: a rule's inputs or outputs over
    the take's cameras without an input function (evaluated once, not once per job)."""
    return expand(pattern, camera=CAMERAS, allow_missing=True)


def calibration_input(wildcards):
    """The participant's calibration folder (the script picks the camera inside it): with the
    simulator on, a directory output of simulate_calibration; else it must exist already.
    """
    folder = Path(DATA) / wildcards.participant / "calibration"
    if not config["simulate"]["enabled"] and not (folder / wildcards.camera).is_dir():
        raise ValueError(
            f"{folder / wildcards.camera}: calibration folder does not exist"
        )
    return str(folder)


def check_raw_study():
    """A real study (simulate off) is checked whole before any job runs (`vtu check`): fail at
    DAG construction listing every problem with its path. With the simulator on, the DAG
    produces the raw study."""
    if config["simulate"]["enabled"] or not workflow.is_main_process:
        return  # a cluster job re-reads the Snakefile: the main process checked already
    problems = raw_check.check_study(config, PARTICIPANTS)
    if problems:
        raise ValueError(raw_check.report(problems))


def participant_yaml_input():
    """participant.yaml as an input where it exists (simulated: always): a pattern when every
    participant has one, else a per-participant lookup made once (one stat per participant,
    not one per job)."""
    pattern = f"{DATA}/{{participant}}/participant.yaml"
    if config["simulate"]["enabled"]:
        return [pattern]
    found = {p: Path(pattern.format(participant=p)).is_file() for p in PARTICIPANTS}
    if all(found.values()):
        return [pattern]
    inputs = {
        p: [pattern.format(participant=p)] if found[p] else [] for p in PARTICIPANTS
    }
    return lambda w: inputs[w.participant]


participant_yaml = participant_yaml_input()
