"""Rule reconstruct: thin entry point (logic in vtukit.motion3d.reconstruct)."""

from vtukit.core.logs import job_log
from vtukit.motion3d.reconstruct import write_take

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]) as log:
    summary = write_take(
        sm.config,
        sm.wildcards.participant,
        sm.wildcards.take,
        list(sm.input.tracks),
        list(sm.input.calibrations),
        list(sm.input.stereo),
        sm.output[0],
        sm.input.participant[0] if sm.input.participant else None,
    )
    for line in summary.splitlines():
        if line.startswith("WARNING "):
            log.warning("%s", line.removeprefix("WARNING "))
        else:
            log.info("%s", line)
