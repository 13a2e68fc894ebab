# Identify and track the markers of a take (vtukit.capture.track), one job per take for all its
# cameras (a job per camera was seconds of work and three DAG nodes per take): per camera the
# tracks CSV, masks and QC overlays, as before; then the take's QC summary over its cameras
# (vtukit.capture.qc: missing / filled per frame, wrong blob counts, unreadable frames).


rule track:
    input:
        take=f"{DATA}/{{participant}}/takes/{{take}}",
        calibrations=per_camera(paths.CALIBRATION),
        participant=participant_yaml,
        layout=resource(config["layout"]),
    output:
        tracks=per_camera(paths.TRACKS),
        masks=directory(per_camera(paths.MASKS)),
        qc=directory(per_camera(paths.QC_CAMERA)),
        summary=paths.QC_SUMMARY,
        frames=paths.QC_SUMMARY_CSV,
    log:
        cameras=per_camera(log_path("track", "{participant}", "{take}", "{camera}")),
        take=log_path("track", "{participant}", "{take}"),
    benchmark:
        bench_path("track", "{participant}", "{take}")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=600,
        runtime=60,
    params:
        cameras=CAMERAS,
        # a changed HSV range, blob, track or quality setting reruns these jobs
        settings=lambda w: TRACK_SETTINGS[w.participant],
    script:
        "../../scripts/track.py"
