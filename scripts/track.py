"""Rule track: thin entry point (logic in vtukit.capture.track)."""

from pathlib import Path

from vtukit.capture.track import track_camera
from vtukit.core.logs import job_log

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]):
    track_camera(
        sm.config,
        sm.wildcards.participant,
        Path(sm.input.take),
        sm.wildcards.camera,
        Path(sm.input.calibration),
        Path(sm.output.tracks),
        Path(sm.output.masks),
        Path(sm.output.qc),
        Path(sm.input.participant[0]) if sm.input.participant else None,
    )
