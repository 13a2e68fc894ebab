# Stage 1: per-camera intrinsics from the participant's chessboard views (logic in vtukit.calibrate).
# The input is the participant's whole calibration folder: with the simulator on it is the
# directory output of simulate_calibration; the script picks the camera's subfolder inside it.


def calibration_outputs():
    return [f"{RESULTS}/{p}/calibration/{c}.yaml" for p in PARTICIPANTS for c in CAMERAS]


def calibration_input(wildcards):
    folder = Path(DATA) / wildcards.participant / "calibration"
    if not config["simulate"]["enabled"] and not (folder / wildcards.camera).is_dir():
        raise ValueError(f"{folder / wildcards.camera}: calibration folder does not exist")
    return str(folder)


rule calibrate:
    input:
        views=calibration_input,
    output:
        f"{RESULTS}/{{participant}}/calibration/{{camera}}.yaml",
    params:
        calibration=config["calibration"],
    log:
        log_path("calibrate", "{participant}", "{camera}"),
    benchmark:
        bench_path("calibrate", "{participant}", "{camera}")
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    script:
        "../../scripts/calibrate.py"
