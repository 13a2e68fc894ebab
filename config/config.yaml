# The embedded demo study: simulated with known ground truth, small enough for a laptop.
# Every key is documented in config/README.md and validated by schemas/config.schema.yaml.
study: demo
data_dir: results/demo/raw         # raw input, exactly the layout a real study must follow
truth_dir: results/demo/truth      # simulator ground truth (the pipeline never reads it)
layout: config/markers.yaml
capture_script: config/capture_script.yaml
viseme_map: config/visemes/thesis20.yaml
cameras: [front, left, right]
fps: 30
participants:
  P01: {}
  P02: {}
simulate:
  enabled: true
  seed: 2015
  script_takes: cover              # capture-script takes covering the direct words' transitions
  # test words, recorded directly (take id w_<word>_<k>): bilabial closure (map), rounding and
  # protrusion (wash); add beef, shoot ... for more (each adds the script takes its transitions
  # need; the demo is kept to ~10 minutes on 2 cores)
  direct_words:
    - {word: map}
    - {word: wash}
    - {word: antidisestablishmentarianism, repeats: 2}   # the thesis's evaluation word + noise floor
  image_format: jpg                # JPEG, full colour resolution (4:4:4): ~65 kB a frame at
  jpeg_quality: 94                 # quality 94, against ~420 kB as PNG (issue 15)
  jpeg_chroma: "444"
calibration:
  board: 9x6
  square_mm: 10.0
  min_views: 8
synth:
  # one word driven from speech audio (espeak-ng, made by scripts/make_demo_audio.py; committed):
  # aligned to its text, synthesized from every bank as results/synth/<bank>/<method>/map_wash.xml
  audio:
    - {file: config/audio/map_wash.flac, text: map wash}
