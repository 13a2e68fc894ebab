# Issue 4, A: stereo extrinsics per camera pair, and 3D reconstruction per take (vtukit.capture.stereo,
# vtukit.motion3d.reconstruct). Mode from config `reconstruct: {mode: orthogonal | triangulate}`.
from vtukit.motion3d.reconstruct import reconstruct_options, stereo_inputs

RECONSTRUCT = reconstruct_options(config)


# stereo_front_left.yaml also matches rule calibrate's {camera}.yaml


rule stereo:
    input:
        views=f"{DATA}/{{participant}}/calibration",
        intrinsics_a=f"{RESULTS}/{{participant}}/calibration/{{a}}.yaml",
        intrinsics_b=f"{RESULTS}/{{participant}}/calibration/{{b}}.yaml",
    output:
        f"{RESULTS}/{{participant}}/calibration/stereo_{{a}}_{{b}}.yaml",
    log:
        log_path("stereo", "{participant}", "{a}_{b}"),
    benchmark:
        bench_path("stereo", "{participant}", "{a}_{b}")
    wildcard_constraints:
        a="|".join(CAMERAS),
        b="|".join(CAMERAS),
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=400,
        runtime=10,
    params:
        calibration=config["calibration"],
    script:
        "../../scripts/stereo.py"


rule reconstruct:
    input:
        tracks=lambda w: expand(
            f"{RESULTS}/{w.participant}/tracks/{w.take}/{{camera}}.csv", camera=CAMERAS
        ),
        calibrations=lambda w: expand(
            f"{RESULTS}/{w.participant}/calibration/{{camera}}.yaml", camera=CAMERAS
        ),
        stereo=lambda w: stereo_inputs(config, w.participant),
        participant=participant_yaml,
    output:
        f"{RESULTS}/{{participant}}/motion/{{take}}.xml",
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
    script:
        "../../scripts/reconstruct.py"
