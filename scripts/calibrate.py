"""Rule calibrate: thin entry point (logic in vtukit.capture.calibrate)."""

from pathlib import Path

from vtukit.capture.calibrate import calibrate_folder, calibration_options, write_calibration
from vtukit.core.logs import job_log

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]) as log:
    camera = sm.wildcards.camera
    result = calibrate_folder(
        Path(sm.input.views) / camera, camera=camera, **calibration_options(sm.params.calibration)
    )
    log.info(
        "%s: rms %s px, %d views used, %d rejected",
        camera,
        result["rms"],
        len(result["views_used"]),
        len(result["views_rejected"]),
    )
    write_calibration(sm.output[0], result)
