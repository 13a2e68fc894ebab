"""Rule track: thin entry point (logic in vtukit.capture.track, vtukit.capture.qc and
vtukit.motion3d.reconstruct): a take's cameras tracked one after another, its QC summary, then
its 3D reconstruction, all logged to the job's one log file."""

from pathlib import Path

from vtukit.capture.qc import summarise_take
from vtukit.capture.track import CameraJob, track_take
from vtukit.core import paths
from vtukit.core.logs import job_log
from vtukit.motion3d.reconstruct import write_take
from vtukit.speech.study import raw_take_dir

sm = snakemake  # noqa: F821 - injected by Snakemake
participant, take = sm.wildcards.participant, sm.wildcards.take
participant_yaml = sm.input.participant[0] if sm.input.participant else None


def take_output(pattern: str, camera: str = "") -> Path:
    return Path(pattern.format(participant=participant, take=take, camera=camera))


cameras = [
    CameraJob(
        camera,
        Path(calibration),
        take_output(paths.TRACKS, camera),
        take_output(paths.MASKS, camera),
        take_output(paths.QC_CAMERA, camera),
    )
    for camera, calibration in zip(sm.params.cameras, sm.input.calibrations, strict=True)
]
with job_log(sm.log[0]) as log:
    take_dir = raw_take_dir(sm.config, participant, take)  # input: it, or its participant's
    track_take(sm.config, participant, take_dir, cameras, participant_yaml)
    summary_yaml = take_output(paths.QC_SUMMARY)
    summary = summarise_take(
        {job.camera: job.qc_dir for job in cameras}, summary_yaml, take_output(paths.QC_SUMMARY_CSV)
    )
    log.info("QC %s: %s (%d problems)", summary_yaml, summary["status"], len(summary["problems"]))
    report = write_take(
        sm.config,
        participant,
        take,
        [str(job.tracks_csv) for job in cameras],
        list(sm.input.calibrations),
        list(sm.input.stereo),
        sm.output.motion,
        participant_yaml,
    )
    for level, line in report:
        log.log(level, "%s", line)
