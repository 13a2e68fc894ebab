# Evaluation (vtukit.evaluate): every synthesized word against the direct recordings of it, per
# participant, bank (own, merged, leave-one-speaker-out) and method, with the noise floor of two
# recordings; then the report's plots. Both are report() outputs of `snakemake --report`.
from vtukit.evaluate.evaluate import WORD_PLOTS, evaluation_inputs

EVALUATION = evaluation_inputs(config)


rule evaluate:
    input:
        **EVALUATION,
        intro=workflow.source_path("../report/workflow.rst"),
    output:
        accuracy_csv=report(
            paths.ACCURACY_CSV, caption="../report/accuracy.rst", category="1 Accuracy"
        ),
        accuracy_json=paths.ACCURACY_JSON,
        summary_md=paths.SUMMARY_MD,
        summary_csv=report(
            paths.SUMMARY_CSV, caption="../report/summary.rst", category="1 Accuracy"
        ),
        overview=paths.OVERVIEW_RST,
    log:
        log_path("evaluate"),
    benchmark:
        bench_path("evaluate")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=800,
        runtime=10,
    script:
        "../../scripts/evaluate.py"


rule plots:
    input:
        bank=paths.SPEAKER_BANK,
        qc=lambda w: expand(
            paths.QC_TAKE, participant=w.participant, take=TAKES[w.participant]
        ),
        calibration=lambda w: expand(
            paths.CALIBRATION, participant=w.participant, camera=CAMERAS
        ),
    output:
        qc=report(
            f"{paths.PLOTS}/{{participant}}/qc.png",
            caption="../report/qc.rst",
            category="3 Quality control",
            subcategory="{participant}",
        ),
        units=report(
            f"{paths.PLOTS}/{{participant}}/units.png",
            caption="../report/units.rst",
            category="4 Bank units",
            subcategory="{participant}",
        ),
    log:
        log_path("plots", "{participant}"),
    benchmark:
        bench_path("plots", "{participant}")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=800,
        runtime=10,
    script:
        "../../scripts/plots.py"


rule word_plots:
    input:
        **EVALUATION,
        evaluation=paths.ACCURACY_CSV,
    output:
        words=report(
            directory(WORD_PLOTS),
            patterns=["{name}.png"],
            caption="../report/words.rst",
            category="2 Synthesized against recorded",
        ),
    log:
        log_path("word_plots"),
    benchmark:
        bench_path("word_plots")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=800,
        runtime=10,
    script:
        "../../scripts/word_plots.py"
