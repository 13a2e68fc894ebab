"""Rule simulate_calibration: thin entry point (logic in vtukit.sim.simulate)."""

from pathlib import Path

from vtukit.core.logs import job_log
from vtukit.sim.simulate import simulate_calibration, write_participant_yaml

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]):
    p = sm.wildcards.participant
    simulate_calibration(sm.config, p, Path(sm.output.raw), Path(sm.params.truth_dir))
    write_participant_yaml(sm.config, p, Path(sm.output.participant))
