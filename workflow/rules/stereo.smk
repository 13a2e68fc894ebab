# Stereo extrinsics of a camera pair from synchronized chessboard views (vtukit.capture.stereo).
# stereo_front_left.yaml also matches rule calibrate's {camera}.yaml: the camera wildcard
# constraint keeps them apart.


rule stereo:
    input:
        views=f"{DATA}/{{participant}}/calibration",
        intrinsics_a=path(paths.CALIBRATION, camera="{a}"),
        intrinsics_b=path(paths.CALIBRATION, camera="{b}"),
    output:
        paths.STEREO,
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
