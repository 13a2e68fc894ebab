# Issue 12: synthesis from every bank (logic in vtukit.synth). One job per bank writes every
# configured word x method: results/synth/<bank>/<method>/<word>.xml. synth_speaker: bank = a
# participant id (its speaker bank, falling back to the merged bank); synth: merged and
# loso_<participant> (the study-wide banks).


from vtukit.synth.synthesize import bank_files, bank_names, synth_outputs, synth_targets

SHARED_SYNTH_BANKS = [b for b in bank_names(config) if b not in PARTICIPANTS]


rule synth_speaker:
    input:
        banks=lambda w: bank_files(w.participant),
    output:
        synth_outputs(config, f"{RESULTS}/synth/{{participant}}"),
    log:
        log_path("synth", "{participant}"),
    benchmark:
        bench_path("synth", "{participant}")
    wildcard_constraints:
        participant="|".join(PARTICIPANTS),
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    params:
        bank=lambda w: w.participant,
        out_dir=lambda w: f"{RESULTS}/synth/{w.participant}",
        settings=config["synth"],
    script:
        "../../scripts/synth.py"


rule synth:
    input:
        banks=lambda w: bank_files(w.bank),
    output:
        synth_outputs(config, f"{RESULTS}/synth/{{bank}}"),
    log:
        log_path("synth", "{bank}"),
    benchmark:
        bench_path("synth", "{bank}")
    wildcard_constraints:
        bank="|".join(SHARED_SYNTH_BANKS),
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    params:
        bank=lambda w: w.bank,
        out_dir=lambda w: f"{RESULTS}/synth/{w.bank}",
        settings=config["synth"],
    script:
        "../../scripts/synth.py"
