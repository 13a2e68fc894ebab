# Stages 4-5 of issue 3: identify and track the markers per take and camera, then QC per take.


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
    conda:
        ENV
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
    log:
        log_path("qc_take", "{participant}", "{take}"),
    benchmark:
        bench_path("qc_take", "{participant}", "{take}")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=200,
        runtime=5,
    params:
        cameras=CAMERAS,
    script:
        "../../scripts/qc.py"
