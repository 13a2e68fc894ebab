"""Rule evaluate: thin entry point (logic in vtukit.evaluate.evaluate)."""

from vtukit.core.config import resolve
from vtukit.core.layout import load_layout
from vtukit.core.logs import job_log
from vtukit.evaluate.evaluate import run_stage

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]) as log:
    out = {**dict(sm.output), "intro": sm.input.intro}
    rows = run_stage(sm.config, load_layout(resolve(sm.config["layout"])), out)
    log.info("%d comparisons -> %s", len(rows), sm.output.summary_md)
