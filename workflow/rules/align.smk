# Forced alignment of a take's audio to its text (vtukit.speech.align), for the takes of a real
# study that bring audio.wav|flac|ogg|mp3 and no alignment file; rule segment asks for it.
# Written under results/, never into the raw take folder.
from vtukit.speech.align import align_input


rule align:
    input:
        unpack(lambda w: align_input(config, w.participant, w.take)),
        participant=participant_yaml,
    output:
        paths.ALIGNMENT,
    log:
        log_path("align", "{participant}", "{take}"),
    benchmark:
        bench_path("align", "{participant}", "{take}")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=400,
        runtime=10,
    script:
        "../../scripts/align.py"
