# A take's capture chain, one job per take: identify and track the markers in each camera
# (vtukit.capture.track: tracks CSV, masks, QC overlays per camera), the take's QC summary over
# its cameras (vtukit.capture.qc), then its 3D reconstruction (vtukit.motion3d.reconstruct, mode
# from config `reconstruct: {mode: orthogonal | triangulate}`; triangulate needs rule stereo's
# files). Tracks, masks and QC are declared as one folder per take (fewer files in the DAG).
# One job instead of a job per camera and one per reconstruction: each was seconds of
# work for a scheduler slot, and a 50-speaker study planned 27 000 of them. The cost: a changed
# reconstruct setting re-tracks the takes (try modes on a few takes with `vtu reconstruct`).
from vtukit.motion3d.reconstruct import reconstruct_options, stereo_inputs

RECONSTRUCT = reconstruct_options(config)


rule track:
    input:
        take=RAW_TAKE,
        calibrations=per_camera(paths.CALIBRATION),
        stereo=stereo_inputs(config, "{participant}"),
        participant=participant_yaml,
        layout=resource(config["layout"]),
    output:
        tracks=directory(paths.TRACKS_TAKE),
        masks=directory(paths.MASKS_TAKE),
        qc=directory(paths.QC_TAKE),
        motion=paths.MOTION,
    log:
        log_path("track", "{participant}", "{take}"),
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
        # a changed HSV range, blob, track, quality or reconstruct setting reruns these jobs
        settings=lambda w: TRACK_SETTINGS[w.participant],
        mode=RECONSTRUCT["mode"],
        fps=config["fps"],
    script:
        "../../scripts/track.py"
