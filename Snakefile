# vtu-pipeline: lip-marker motion capture -> Viseme Transition Units.
# Run: snakemake --cores N [--configfile config/config.yaml]. See README.md and config/README.md.
import sys

from snakemake.utils import min_version

min_version("9.0")
sys.path.insert(0, workflow.basedir)

from vtukit.core.config import ConfigError, validate_config
from vtukit.intake.discover import resolve_auto

# --configfile replaces the demo config rather than merging into it (Snakemake merges dicts).
if not config:

    configfile: "config/config.yaml"


# participants / takes: auto from data_dir, then the schema's checks and defaults, with
# short errors (the key, what is allowed)
try:
    config.update(
        validate_config(
            resolve_auto(config), " ".join(map(str, workflow.configfiles)) or "config"
        )
    )
except ConfigError as exc:
    sys.exit(f"Error: {exc}")


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/calibrate.smk"
include: "workflow/rules/stereo.smk"
include: "workflow/rules/track.smk"
include: "workflow/rules/align.smk"
include: "workflow/rules/segment.smk"
include: "workflow/rules/bank.smk"
include: "workflow/rules/synth.smk"
include: "workflow/rules/evaluate.smk"
include: "workflow/rules/export.smk"


# The report's front page: the evaluation's overview (intro + summary table) once it exists.
report: overview_page()


check_raw_study()


# The study's end products; every take's raw data, tracks and QC summary are inputs of them (each
# file a target twice over is DAG work for nothing at 9 000 takes).
rule all:
    default_target: True
    input:
        calibration_outputs(),
        motion_targets(config, PARTICIPANTS, TAKES),
        bank_targets(config),
        synth_targets(config),
        evaluation_targets(config),
        export_targets(config),
