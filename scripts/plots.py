"""Rule plots: thin entry point (logic in vtukit.evaluate.evaluate.run_plots)."""

from vtukit.core.logs import job_log
from vtukit.evaluate.evaluate import run_plots

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]) as log:
    run_plots(sm.config, sm.wildcards.participant)
    log.info("%s: plots -> %s", sm.wildcards.participant, sm.output.qc)
