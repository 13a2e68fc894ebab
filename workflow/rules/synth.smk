# Synthesis from every bank chain (logic in vtukit.synth). One job per chain writes
# every configured word and audio file (synth.audio, timed by the audio; named by the file's stem)
# x method: results/synth/<bank>/<method>/<word>.xml, bank = <p>+merged
# (the speaker's bank, then the merged bank for what it lacks), merged or loso_<p>. All are
# study-wide: <p>+merged depends on every speaker through the merged bank.


import re

from vtukit.synth.synthesize import (
    bank_files,
    bank_names,
    synth_audio_files,
    synth_outputs,
    synth_targets,
)


rule synth:
    input:
        banks=lambda w: bank_files(w.bank),
        audio=synth_audio_files(config),
    output:
        synth_outputs(config, paths.SYNTH_DIR),
    log:
        log_path("synth", "{bank}"),
    benchmark:
        bench_path("synth", "{bank}")
    wildcard_constraints:
        bank="|".join(re.escape(b) for b in bank_names(config)),
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    params:
        out_dir=lambda w: paths.SYNTH_DIR.format(bank=w.bank),
        settings=config["synth"],
    script:
        "../../scripts/synth.py"
