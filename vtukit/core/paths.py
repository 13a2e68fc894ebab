"""Every output path of the workflow, written once (ARCHITECTURE.md's output contract).

Each is a Snakemake pattern ({participant}, {take}, {camera}, ...) relative to the working
directory; Python code fills it with str.format, the rule files use it as it is.
"""

from __future__ import annotations

RESULTS = "results"

CALIBRATION = RESULTS + "/{participant}/calibration/{camera}.yaml"
STEREO = RESULTS + "/{participant}/calibration/stereo_{a}_{b}.yaml"
TRACKS_TAKE = RESULTS + "/{participant}/tracks/{take}"  # <camera>.csv below it
TRACKS = TRACKS_TAKE + "/{camera}.csv"
MASKS_TAKE = RESULTS + "/{participant}/masks/{take}"  # one folder per camera below it
MASKS = MASKS_TAKE + "/{camera}"
QC_TAKE = RESULTS + "/{participant}/qc/{take}"  # camera folders and the take's summary
QC_CAMERA = QC_TAKE + "/{camera}"
QC_SUMMARY = QC_TAKE + "/summary.yaml"
QC_SUMMARY_CSV = QC_TAKE + "/summary.csv"
ALIGNMENT = RESULTS + "/{participant}/alignment/{take}.TextGrid"  # from the take's audio
MOTION = RESULTS + "/{participant}/motion/{take}.xml"
VTU_DIR = RESULTS + "/{participant}/vtu"
SPEAKER_BANK = RESULTS + "/{participant}/bank.xml"
MERGED_BANK = RESULTS + "/bank/merged.xml"
LOSO_BANK = RESULTS + "/bank/loso/{participant}.xml"
SYNTH_DIR = RESULTS + "/synth/{bank}"  # <method>/<word>.xml below it
EXPORTS_DIR = RESULTS + "/exports/{bank}"  # <method>/<word>.{blend,glb,usda,py} below it
REPORTS = RESULTS + "/reports"
ACCURACY_CSV = REPORTS + "/accuracy.csv"
ACCURACY_JSON = REPORTS + "/accuracy.json"
SUMMARY_MD = REPORTS + "/summary.md"
SUMMARY_CSV = REPORTS + "/summary.csv"
PLOTS = REPORTS + "/plots"
OVERVIEW_RST = REPORTS + "/overview.rst"  # the HTML report's front page
REPORT_HTML = RESULTS + "/report.html"
LOGS = RESULTS + "/logs"
BENCHMARKS = RESULTS + "/benchmarks"


def qc_summary(qc_take: str) -> str:
    """The QC summary inside a take's QC folder (an input of rules that read the summary)."""
    return qc_take + QC_SUMMARY.removeprefix(QC_TAKE)


def path(pattern: str, **wildcards: str) -> str:
    """`pattern` with the given wildcards filled; the others stay as {name} for expand()."""
    names = {w: "{" + w + "}" for w in _wildcards(pattern)}
    return pattern.format(**{**names, **wildcards})


def _wildcards(pattern: str) -> list[str]:
    import string

    return [name for _, name, _, _ in string.Formatter().parse(pattern) if name]
