"""Rule qc_take: thin entry point (logic in vtukit.capture.qc)."""

from pathlib import Path

from vtukit.capture.qc import summarise_take
from vtukit.core.logs import job_log

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]):
    qc_dirs = {camera: Path(d) for camera, d in zip(sm.params.cameras, sm.input.qc, strict=True)}
    summarise_take(qc_dirs, Path(sm.output.summary), Path(sm.output.frames))
