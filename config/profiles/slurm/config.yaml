# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, pinned in
# requirements.lock). Use: snakemake --profile config/profiles/slurm --configfile STUDY.yaml
# Site settings come from the environment, so this file needs no edits per site:
#   VTU_SLURM_ACCOUNT    sbatch -A (empty: the plugin tries sacct, then submits without one)
#   VTU_SLURM_PARTITION  sbatch -p (empty: the cluster's default partition)
# Command-line options override anything here (e.g. --jobs 20, --slurm-status-command sacct).
executor: slurm
jobs: 100                       # most jobs (group jobs count as one) queued or running at once
latency-wait: 60                # shared file systems may show a job's outputs late
rerun-incomplete: true          # a killed or timed-out job's outputs are redone, never trusted
printshellcmds: true
# Without slurmdbd, sacct never answers: squeue reads the controller (needs MinJobAge >= 300 s).
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 20

# Every rule states threads/mem_mb/runtime in workflow/rules; these are for rules that do not
# (and the site keys). runtime is minutes, mem_mb megabytes: --time and --mem of sbatch.
default-resources:
  mem_mb: 1000
  runtime: 30
  slurm_account: "__import__('os').environ.get('VTU_SLURM_ACCOUNT', '')"
  slurm_partition: "__import__('os').environ.get('VTU_SLURM_PARTITION', '')"

# Sizes for the demo-scale study (320-640 px frames, a few hundred frames per take).
# Raise them here, not in the rules, when a site's takes are longer or frames larger.
set-threads:
  simulate_takes: 4             # a simulated participant's takes, 4 side by side (nodes with
                                # fewer CPUs: --max-threads N)
  calibrate: 1
  track: 1
set-resources:
  simulate_takes:
    mem_mb: 2500
    runtime: 120
  calibrate:
    mem_mb: 800
    runtime: 15
  track:                        # one job per take: its cameras one after another
    mem_mb: 1000
    runtime: 90

# Job grouping: a participant's setup (calibration render, per-camera and stereo calibration)
# is one group job; a batch of takes (each tracked, QC'd and reconstructed in one job) another;
# a participant's segmentation, bank and plots a third; the study's banks, synthesis and
# evaluation the last. group-components packs that many participants or takes into one
# submission. A study of P participants x T takes then needs about P/4 + T*P/4 + P/4 + 1
# submissions instead of one per job (more than P*T). A simulated participant's render
# (simulate_takes) goes on its own: its takes' track jobs start as soon as it ends.
# A group asks for the threads and mem_mb of the jobs that may run at once (summed, capped by
# `cores:` below, beyond which they run in series) and the runtime summed along the series.
# Rules named here that a workflow version lacks are ignored.
groups:
  simulate_calibration: participant_setup
  calibrate: participant_setup
  stereo: participant_setup
  track: take_chain
  segment: participant_results
  speaker_bank: participant_results
  plots: participant_results
  merged_bank: study_results     # the study's banks, synthesis and evaluation: short jobs
  loso_bank: study_results       # (seconds each), submitted together
  synth: study_results
  evaluate: study_results
  word_plots: study_results
group-components:
  participant_setup: 4
  take_chain: 4
  participant_results: 4
  study_results: 100
# The most cores one group job asks of a node (set it to the nodes' CPU count): a group's jobs
# beyond it run one after another. On a cluster it does not limit how many jobs run at once.
cores: 4
