"""Rules speaker_bank, merged_bank, loso_bank: thin entry point (logic in vtukit.vtu.bank)."""

from vtukit.core.logs import job_log
from vtukit.vtu.bank import build_speaker_bank, merge_banks, read_bank, write_bank

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]) as log:
    if sm.params.kind == "speaker":
        bank = build_speaker_bank(sm.input.vtu, sm.config, sm.wildcards.participant)
    else:
        banks = [read_bank(path) for path in sm.input.banks]
        bank = merge_banks(banks, sm.config, sm.params.kind, sm.params.held_out)
    write_bank(sm.output.bank, bank)
    log.info("%d units, %d transitions missing", len(bank.units), len(bank.coverage))
