"""Rule align: thin entry point (logic in vtukit.speech.align)."""

from vtukit.core.logs import job_log
from vtukit.speech.align import align_take

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]) as log:
    alignment = align_take(
        sm.config,
        sm.wildcards.take,
        sm.input.audio,
        sm.output[0],
        sm.input.participant[0] if sm.input.participant else None,
    )
    log.info(
        "%d words in %.2f s, mean score %.1f per speech frame",
        len(alignment.spoken_words()),
        alignment.duration,
        alignment.score,
    )
