# 3D reconstruction per take (vtukit.motion3d.reconstruct). Mode from config
# `reconstruct: {mode: orthogonal | triangulate}`; triangulate needs rule stereo's files.
from vtukit.motion3d.reconstruct import reconstruct_options, stereo_inputs

RECONSTRUCT = reconstruct_options(config)


rule reconstruct:
    input:
        tracks=per_camera(paths.TRACKS),
        calibrations=per_camera(paths.CALIBRATION),
        stereo=stereo_inputs(config, "{participant}"),
        participant=participant_yaml,
        layout=resource(config["layout"]),
    output:
        paths.MOTION,
    log:
        log_path("reconstruct", "{participant}", "{take}"),
    benchmark:
        bench_path("reconstruct", "{participant}", "{take}")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=400,
        runtime=10,
    params:
        mode=RECONSTRUCT["mode"],
        fps=config["fps"],
    script:
        "../../scripts/reconstruct.py"
