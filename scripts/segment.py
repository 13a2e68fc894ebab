"""Rule segment: thin entry point (logic in vtukit.segment)."""

from vtukit.logs import job_log
from vtukit.segment import segment_participant
from vtukit.study import viseme_map

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]) as log:
    written = segment_participant(
        list(sm.input.motion), list(sm.input.takes), viseme_map(sm.config), sm.output.vtu
    )
    log.info("%d VTU files in %s", len(written), sm.output.vtu)
