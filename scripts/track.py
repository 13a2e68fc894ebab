"""Rule track: thin entry point (logic in vtukit.capture.track and vtukit.capture.qc)."""

from pathlib import Path

from vtukit.capture.qc import summarise_take
from vtukit.capture.track import CameraJob, track_take
from vtukit.core.logs import job_log

sm = snakemake  # noqa: F821 - injected by Snakemake
outputs = zip(
    sm.params.cameras,
    sm.input.calibrations,
    sm.output.tracks,
    sm.output.masks,
    sm.output.qc,
    sm.log.cameras,
    strict=True,
)
cameras, logs = [], {}
for camera, calibration, tracks, masks, qc, log in outputs:
    cameras.append(CameraJob(camera, Path(calibration), Path(tracks), Path(masks), Path(qc)))
    logs[camera] = log
track_take(  # each camera logs to its own file
    sm.config,
    sm.wildcards.participant,
    Path(sm.input.take),
    cameras,
    Path(sm.input.participant[0]) if sm.input.participant else None,
    camera_log=lambda camera: job_log(logs[camera]),
)
with job_log(sm.log.take) as log:  # the take's QC summary over its cameras
    qc_dirs = {job.camera: job.qc_dir for job in cameras}
    summary = summarise_take(qc_dirs, Path(sm.output.summary), Path(sm.output.frames))
    log.info(
        "QC %s: %s (%d problems)", sm.output.summary, summary["status"], len(summary["problems"])
    )
