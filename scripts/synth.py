"""Rule synth: thin entry point (logic in vtukit.synth.synthesize)."""

from vtukit.core.logs import job_log
from vtukit.synth.synthesize import run_stage

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]) as log:
    done = run_stage(sm.config, list(sm.input.banks), sm.wildcards.bank, sm.params.out_dir)
    worst = max(
        (float(s.provenance["attrs"].get("max_position_after", 0)) for s in done), default=0.0
    )
    log.info("%d tracks, largest joint position jump after blending %.2e", len(done), worst)
