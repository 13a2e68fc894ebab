"""Rule simulate_takes: thin entry point (logic in vtukit.sim.simulate)."""

from pathlib import Path

from vtukit.core.logs import job_log
from vtukit.sim.simulate import simulate_takes
from vtukit.speech.study import take_spec

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]):
    simulate_takes(
        sm.config,
        sm.wildcards.participant,
        [take_spec(sm.config, take) for take in sm.params.takes],
        Path(sm.output.raw),
        Path(sm.output.truth),
        workers=sm.threads,
    )
