"""Rule simulate_take: thin entry point (logic in vtukit.sim.simulate)."""

from pathlib import Path

from vtukit.core.logs import job_log
from vtukit.sim.simulate import simulate_take

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]):
    simulate_take(
        sm.config,
        sm.wildcards.participant,
        sm.params.spec,
        Path(sm.output.raw),
        Path(sm.output.truth),
    )
