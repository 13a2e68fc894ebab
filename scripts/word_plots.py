"""Rule word_plots: thin entry point (logic in vtukit.evaluate.evaluate.run_word_plots)."""

from vtukit.core.logs import job_log
from vtukit.evaluate.evaluate import run_word_plots

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]) as log:
    written = run_word_plots(sm.config, sm.output.words)
    log.info("%d word plots -> %s", len(written), sm.output.words)
