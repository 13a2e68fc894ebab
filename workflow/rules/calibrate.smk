# Per-camera intrinsics from the participant's chessboard views (logic in vtukit.capture.calibrate).
# The input is the participant's whole calibration folder: with the simulator on it is the
# directory output of simulate_calibration; the script picks the camera's subfolder inside it.


rule calibrate:
    input:
        views=calibration_input,
    output:
        paths.CALIBRATION,
    log:
        log_path("calibrate", "{participant}", "{camera}"),
    benchmark:
        bench_path("calibrate", "{participant}", "{camera}")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    params:
        calibration=config["calibration"],
    script:
        "../../scripts/calibrate.py"
