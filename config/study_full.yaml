# The whole Table 4.3 capture script for 5 participants (benchmarks; not run by `make test`).
# Run: snakemake --cores N --configfile config/study_full.yaml
study: full
data_dir: results/full/raw
truth_dir: results/full/truth
layout: config/markers.yaml
capture_script: config/capture_script.yaml
viseme_map: config/visemes/thesis20.yaml
cameras: [front, left, right]
fps: 30
participants:
  P01: {}
  P02: {}
  P03: {}
  P04: {}
  P05: {}
simulate:
  enabled: true
  seed: 2015
  script_takes: all
  direct_words:
    - {word: map}
    - {word: beef}
    - {word: shoot}
    - {word: wash}
    - {word: antidisestablishmentarianism, repeats: 2}
  image_format: png
