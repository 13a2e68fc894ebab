# Shared definitions: study plan from config, paths, wildcard constraints.
import sys
from pathlib import Path

sys.path.insert(0, str(Path(workflow.basedir)))

from vtukit.config import ID_PATTERN
from vtukit.study import participant_takes, take_spec

DATA = config["data_dir"]
TRUTH = config["truth_dir"]
RESULTS = "results"
PARTICIPANTS = list(config["participants"])
CAMERAS = list(config["cameras"])
TAKES = {p: participant_takes(config, p) for p in PARTICIPANTS}


wildcard_constraints:
    participant=ID_PATTERN,
    take=ID_PATTERN,
    camera=ID_PATTERN,


def log_path(rule_name, *parts):
    return f"{RESULTS}/logs/{rule_name}/" + "/".join(parts) + ".log"


def bench_path(rule_name, *parts):
    return f"{RESULTS}/benchmarks/{rule_name}/" + "/".join(parts) + ".tsv"
