# Snakemake profile for one machine. Use: snakemake --profile config/profiles/local
# Threads and memory come from the rules (workflow/rules); --cores and --resources cap the total.
cores: 2
resources:
  mem_mb: 4000
rerun-incomplete: true          # a killed run's outputs are redone, never trusted
printshellcmds: true
