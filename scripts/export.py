"""Rules export_blender, export_usd, export_maya: thin entry point (logic in vtukit.exports)."""

from vtukit.core.logs import job_log
from vtukit.exports.export import run_stage

sm = snakemake  # noqa: F821 - injected by Snakemake
with job_log(sm.log[0]) as log:
    audio = list(sm.input.get("audio", []))  # Blender: the audio the word was timed by, if any
    keys = run_stage(sm.config, sm.params.format, sm.input.xml, sm.output[0], audio)
    keyed = sum(len(t.frames) for t in keys.tracks)
    log.info("%s: %d controllers, %d frames, %d keys", sm.output[0], len(keys.tracks),
             keys.frame_count, keyed)  # fmt: skip
