# Stages 4-5 of issue 3: identify and track the markers per take and camera, then QC per take.
from vtukit.track import missing_inputs


def track_outputs():
    """Every tracks CSV and every take's QC summary (for rule all)."""
    outputs = []
    for p in PARTICIPANTS:
        check_track_inputs(p)
        for t in TAKES[p]:
            outputs += [f"{RESULTS}/{p}/tracks/{t}/{c}.csv" for c in CAMERAS]
            outputs.append(f"{RESULTS}/{p}/qc/{t}/summary.yaml")
    return outputs


def check_track_inputs(participant):
    """A real study (simulate off) must bring every take and camera folder: fail at DAG
    construction naming the paths. With the simulator on, the DAG produces them."""
    if config["simulate"]["enabled"]:
        return
    missing = missing_inputs(DATA, participant, TAKES[participant], CAMERAS)
    if missing:
        raise ValueError("missing raw input:\n  " + "\n  ".join(missing))


def participant_yaml(wildcards):
    path = f"{DATA}/{wildcards.participant}/participant.yaml"
    return [path] if config["simulate"]["enabled"] or Path(path).is_file() else []


rule track:
    input:
        take=f"{DATA}/{{participant}}/takes/{{take}}",
        calibration=f"{RESULTS}/{{participant}}/calibration/{{camera}}.yaml",
        participant=participant_yaml,
    output:
        tracks=f"{RESULTS}/{{participant}}/tracks/{{take}}/{{camera}}.csv",
        masks=directory(f"{RESULTS}/{{participant}}/masks/{{take}}/{{camera}}"),
        qc=directory(f"{RESULTS}/{{participant}}/qc/{{take}}/{{camera}}"),
    log:
        log_path("track", "{participant}", "{take}", "{camera}"),
    benchmark:
        bench_path("track", "{participant}", "{take}", "{camera}")
    threads: 1
    resources:
        mem_mb=600,
        runtime=30,
    script:
        "../../scripts/track.py"


rule qc_take:
    input:
        tracks=lambda w: expand(
            f"{RESULTS}/{w.participant}/tracks/{w.take}/{{camera}}.csv", camera=CAMERAS
        ),
        qc=lambda w: expand(
            f"{RESULTS}/{w.participant}/qc/{w.take}/{{camera}}", camera=CAMERAS
        ),
    output:
        summary=f"{RESULTS}/{{participant}}/qc/{{take}}/summary.yaml",
        frames=f"{RESULTS}/{{participant}}/qc/{{take}}/summary.csv",
    params:
        cameras=CAMERAS,
    log:
        log_path("qc_take", "{participant}", "{take}"),
    benchmark:
        bench_path("qc_take", "{participant}", "{take}")
    threads: 1
    resources:
        mem_mb=200,
        runtime=5,
    script:
        "../../scripts/qc.py"
