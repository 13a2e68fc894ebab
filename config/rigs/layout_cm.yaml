# An example rig for `vtu synth --rig` (vtukit/synth/rig.py, thesis section 4.3.2):
# the controllers at the marker layout's neutral positions (config/markers.yaml) in cm,
# 1 Maya unit = 1 cm, and the layout's lip size: width 5.0 (commissure to commissure),
# height 1.75 (upper to lower centre), depth 1.2 (lip centre to commissure).
name: layout-cm
lips: {width: 5.0, height: 1.75, depth: 1.2}
controllers:
  1: [-2.50, 0.00, -1.20]   # commissure_image_left
  2: [-1.85, 0.46, -0.70]   # upper_lateral_left
  3: [-1.85, -0.52, -0.72]   # lower_lateral_left
  4: [-1.25, 0.68, -0.34]   # upper_mid_left
  5: [-1.25, -0.78, -0.38]   # lower_mid_left
  6: [-0.62, 0.84, -0.10]   # cupid_bow_left
  7: [-0.62, -0.94, -0.14]   # lower_inner_left
  8: [0.00, 0.76, 0.00]   # upper_centre
  9: [0.00, -0.99, -0.04]   # lower_centre
  10: [0.62, 0.84, -0.10]   # cupid_bow_right
  11: [0.62, -0.94, -0.14]   # lower_inner_right
  12: [1.25, 0.68, -0.34]   # upper_mid_right
  13: [1.25, -0.78, -0.38]   # lower_mid_right
  14: [1.85, 0.46, -0.70]   # upper_lateral_right
  15: [1.85, -0.52, -0.72]   # lower_lateral_right
  16: [2.50, 0.00, -1.20]   # commissure_image_right
  17: [0.00, -3.80, -0.60]   # chin
