# Identify and track the markers per take and camera (vtukit.capture.track): tracks CSV, masks,
# QC overlays.


rule track:
    input:
        take=f"{DATA}/{{participant}}/takes/{{take}}",
        calibration=paths.CALIBRATION,
        participant=participant_yaml,
        layout=resource(config["layout"]),
    output:
        tracks=paths.TRACKS,
        masks=directory(paths.MASKS),
        qc=directory(paths.QC_CAMERA),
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
    params:
        # a changed HSV range, blob, track or quality setting reruns these jobs
        settings=lambda w: track_settings(config, w.participant),
    script:
        "../../scripts/track.py"
