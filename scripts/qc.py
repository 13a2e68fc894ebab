"""Rule qc_take: thin entry point (logic in vtukit.qc)."""

from pathlib import Path

from vtukit.logs import job_log
from vtukit.qc import summarise_take

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]):
    qc_dirs = {camera: Path(d) for camera, d in zip(sm.params.cameras, sm.input.qc, strict=True)}
    summarise_take(qc_dirs, Path(sm.output.summary), Path(sm.output.frames))
