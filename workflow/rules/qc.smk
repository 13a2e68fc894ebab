# The per-take QC summary over its cameras (vtukit.capture.qc): missing / filled per frame,
# wrong blob counts, unreadable frames.


rule qc_take:
    input:
        tracks=lambda w: expand(
            paths.TRACKS, participant=w.participant, take=w.take, camera=CAMERAS
        ),
        qc=lambda w: expand(
            paths.QC_CAMERA, participant=w.participant, take=w.take, camera=CAMERAS
        ),
    output:
        summary=paths.QC_SUMMARY,
        frames=paths.QC_SUMMARY_CSV,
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
