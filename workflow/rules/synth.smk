# Issue 12: synthesis from every bank (logic in vtukit.synth). One job per bank writes every
# configured word x method: results/synth/<bank>/<method>/<word>.xml, bank = a participant id
# (its speaker bank, falling back to the merged bank), merged, or loso_<participant>.


from vtukit.synth.synthesize import bank_files, bank_names, synth_outputs, synth_targets


wildcard_constraints:
    bank="|".join(bank_names(config)),


rule synth:
    input:
        banks=lambda w: bank_files(w.bank),
    output:
        synth_outputs(config, f"{RESULTS}/synth/{{bank}}"),
    log:
        log_path("synth", "{bank}"),
    benchmark:
        bench_path("synth", "{bank}")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    params:
        out_dir=lambda w: f"{RESULTS}/synth/{w.bank}",
        settings=config["synth"],
    script:
        "../../scripts/synth.py"
