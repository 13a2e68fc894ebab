"""Rule stereo: thin entry point (logic in vtukit.capture.stereo)."""

from pathlib import Path

from vtukit.capture.stereo import Intrinsics, stereo_calibrate, stereo_options, write_stereo
from vtukit.core.logs import job_log

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]) as log:
    a, b = sm.wildcards.a, sm.wildcards.b
    extrinsics = Path(sm.input.views) / "extrinsics"
    result = stereo_calibrate(
        extrinsics / a,
        extrinsics / b,
        Intrinsics.load(sm.input.intrinsics_a),
        Intrinsics.load(sm.input.intrinsics_b),
        (a, b),
        **stereo_options(sm.params.calibration),
    )
    log.info(
        "%s+%s: rms %s px, baseline %.2f mm, %d views used, %d rejected",
        a,
        b,
        result["rms"],
        result["baseline_mm"],
        len(result["views_used"]),
        len(result["views_rejected"]),
    )
    write_stereo(sm.output[0], result)
