# Speaker banks, the merged bank and leave-one-speaker-out banks (logic in vtukit.vtu.bank).
# merged/loso read only the speaker banks, so a new participant reruns its own chain and these.


from vtukit.vtu.bank import bank_settings, speaker_banks


rule speaker_bank:
    input:
        vtu=paths.VTU_DIR,
        viseme_map=resource(config["viseme_map"]),
        capture_script=resource(config["capture_script"]),
    output:
        bank=paths.SPEAKER_BANK,
    log:
        log_path("speaker_bank", "{participant}"),
    benchmark:
        bench_path("speaker_bank", "{participant}")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    params:
        kind="speaker",
        held_out="",
        settings=bank_settings(config),
    script:
        "../../scripts/bank.py"


rule merged_bank:
    input:
        banks=speaker_banks(config),
        viseme_map=resource(config["viseme_map"]),
        capture_script=resource(config["capture_script"]),
    output:
        bank=paths.MERGED_BANK,
    log:
        log_path("merged_bank"),
    benchmark:
        bench_path("merged_bank")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    params:
        kind="merged",
        held_out="",
        settings=bank_settings(config),
    script:
        "../../scripts/bank.py"


rule loso_bank:
    input:
        banks=lambda w: speaker_banks(config, exclude=w.participant),
        viseme_map=resource(config["viseme_map"]),
        capture_script=resource(config["capture_script"]),
    output:
        bank=paths.LOSO_BANK,
    log:
        log_path("loso_bank", "{participant}"),
    benchmark:
        bench_path("loso_bank", "{participant}")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    params:
        kind="loso",
        held_out=lambda w: w.participant,
        settings=bank_settings(config),
    script:
        "../../scripts/bank.py"
