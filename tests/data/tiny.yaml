# A tiny simulated study for the tests: one participant, small frames, few views.
# data_dir / truth_dir are relative to the working directory the test runs snakemake in.
study: tiny
data_dir: raw
truth_dir: truth
cameras: [front, left, right]
fps: 30
participants:
  T01: {}
simulate:
  enabled: true
  seed: 7
  script_takes: cover
  direct_words:
    - {word: map}
  supersample: 3
  calibration: {good_views: 8, cut_off_views: 1, blurred_views: 1, extrinsic_views: 2}
  rig:
    resolution: [320, 240]
    cameras:
      front: {azimuth_deg: 0, focal_px: 725}
      left: {azimuth_deg: -90, focal_px: 725}
      right: {azimuth_deg: 90, focal_px: 725}
calibration:
  min_views: 5
