# The 17-marker layout of the thesis (Fig. 4.3, section 4.2.5) as used by the simulator and the
# tracker. Head frame, millimetres: origin at the front of the lips' centre at rest, x towards the
# front camera's image right (the speaker's left), y up, z towards the front camera.
#
# Dome radius: the thesis says "semi-spheres with a 4mm radius". Sixteen 8 mm-wide domes cannot
# sit apart on a 50 mm mouth (nine columns 6.25 mm apart), so the default here is the other reading
# of the thesis, 4 mm across (radius 2 mm). Set radius_mm: 4.0 to simulate the literal reading;
# the blobs then merge in the front view too.
radius_mm: 2.0
colour_bgr: [168, 72, 22]   # cobalt blue, linear-ish BGR before shading
markers:
  - {id: 1,  name: commissure_image_left, neutral_mm: [-25.0,  0.0, -12.0], depth_from: left,  role: commissure}
  - {id: 2,  name: upper_lateral_left,    neutral_mm: [-18.5,  4.6,  -7.0], depth_from: left,  role: upper}
  - {id: 3,  name: lower_lateral_left,    neutral_mm: [-18.5, -5.2,  -7.2], depth_from: left,  role: lower}
  - {id: 4,  name: upper_mid_left,        neutral_mm: [-12.5,  6.8,  -3.4], depth_from: left,  role: upper}
  - {id: 5,  name: lower_mid_left,        neutral_mm: [-12.5, -7.8,  -3.8], depth_from: left,  role: lower}
  - {id: 6,  name: cupid_bow_left,        neutral_mm: [ -6.2,  8.4,  -1.0], depth_from: left,  role: upper}
  - {id: 7,  name: lower_inner_left,      neutral_mm: [ -6.2, -9.4,  -1.4], depth_from: left,  role: lower}
  - {id: 8,  name: upper_centre,          neutral_mm: [  0.0,  7.6,   0.0], depth_from: left,  role: upper}
  - {id: 9,  name: lower_centre,          neutral_mm: [  0.0, -9.9,  -0.4], depth_from: left,  role: lower}
  - {id: 10, name: cupid_bow_right,       neutral_mm: [  6.2,  8.4,  -1.0], depth_from: right, role: upper}
  - {id: 11, name: lower_inner_right,     neutral_mm: [  6.2, -9.4,  -1.4], depth_from: right, role: lower}
  - {id: 12, name: upper_mid_right,       neutral_mm: [ 12.5,  6.8,  -3.4], depth_from: right, role: upper}
  - {id: 13, name: lower_mid_right,       neutral_mm: [ 12.5, -7.8,  -3.8], depth_from: right, role: lower}
  - {id: 14, name: upper_lateral_right,   neutral_mm: [ 18.5,  4.6,  -7.0], depth_from: right, role: upper}
  - {id: 15, name: lower_lateral_right,   neutral_mm: [ 18.5, -5.2,  -7.2], depth_from: right, role: lower}
  - {id: 16, name: commissure_image_right, neutral_mm: [25.0,  0.0, -12.0], depth_from: right, role: commissure}
  - {id: 17, name: chin,                  neutral_mm: [  0.0, -38.0, -6.0], depth_from: left,  role: chin}
# Which markers each camera is expected to see at rest (the tracker's template; the simulator
# decides visibility per frame from the geometry).
cameras:
  front: {sees: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}
  left:  {sees: [1, 2, 3, 4, 5, 6, 7, 8, 9, 17]}
  right: {sees: [8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}
