"""Render docs/rig_map.png: the demo bank's "map" keyed onto a Blender rig (vtu blender's scene,
empties), three frames (rest, the most open, the most closed), Cycles on the CPU at low
samples. Needs bpy (requirements-extras.txt).

    PYTHONPATH=. .venv/bin/python docs/rig_picture.py
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import bpy
import numpy as np
import OpenImageIO as oiio

from vtukit.core.config import PROJECT_DIR
from vtukit.exports.blender import build_scene
from vtukit.exports.keys import motion_keys
from vtukit.synth.frontend import from_text, map_for_bank
from vtukit.synth.rig import load_rig
from vtukit.synth.synthesize import load_chain, synthesize

BANK = PROJECT_DIR / "tests/data/synth/P01_map_wash.xml"
RIG = PROJECT_DIR / "config/rigs/layout_cm.yaml"
OUT = PROJECT_DIR / "docs/rig_map.png"
OUTLINE = (1, 2, 4, 6, 8, 10, 12, 14, 16, 15, 13, 11, 9, 7, 5, 3)  # upper lip, then lower
SIZE, SAMPLES = 300, 16
BACKGROUND = np.array([1.0, 1.0, 1.0])
AZIMUTH = np.radians(25)  # a little from the image right, so that depth shows


def mouth_keys():
    chain = load_chain([BANK])
    synth = synthesize(from_text("map", map_for_bank("thesis20", None, "docs"), None), chain)
    return motion_keys(synth.motion, "map", load_rig(RIG))


def pick_frames(keys) -> list[int]:
    tracks = {t.marker: t for t in keys.tracks}
    opening = tracks[8].values[:, 1] - tracks[9].values[:, 1]  # upper minus lower centre
    frames = tracks[8].frames
    return sorted({keys.first, int(frames[np.argmin(opening)]), int(frames[np.argmax(opening)])})


def material(name: str, rgb: tuple[float, float, float], roughness: float):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*rgb, 1.0)
    bsdf.inputs["Roughness"].default_value = roughness
    return mat


def dress(scene, keys) -> None:
    """A blue sphere on every controller (they follow its keys) and a camera and lights."""
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.16, segments=24, ring_count=12)
    sphere = bpy.context.active_object
    sphere.data.materials.append(material("marker", (0.1, 0.3, 0.95), 0.3))
    bpy.ops.object.shade_smooth()
    scene.collection.objects.unlink(sphere)
    for track in keys.tracks:
        if len(track.frames):
            dot = bpy.data.objects.new(f"{track.name}_dot", sphere.data)
            dot.parent = bpy.data.objects[track.name]
            scene.collection.objects.link(dot)
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    camera.data.type, camera.data.ortho_scale = "ORTHO", 6.6
    look_at = np.array([0.0, 0.6, -1.85])  # between lip centres and commissures in depth
    camera.location = look_at + 20 * np.array([np.sin(AZIMUTH), -np.cos(AZIMUTH), 0.0])
    camera.rotation_euler = (np.pi / 2, 0.0, AZIMUTH)
    scene.collection.objects.link(camera)
    scene.camera = camera
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    sun.data.energy, sun.rotation_euler = 3.0, (1.1, 0.0, 0.5)
    scene.collection.objects.link(sun)
    scene.world = bpy.data.worlds.new("world")
    scene.world.color = (0.8, 0.8, 0.8)  # ambient light; the background is composited
    scene.render.engine, scene.cycles.device, scene.cycles.samples = "CYCLES", "CPU", SAMPLES
    scene.cycles.use_denoising = False
    scene.render.resolution_x = scene.render.resolution_y = SIZE
    scene.render.film_transparent = True


def lips(scene, frame: int):
    """The lip outline (a tube) through the controllers' evaluated positions at `frame`."""
    scene.frame_set(frame)
    points = []
    for marker in OUTLINE:
        obj = bpy.data.objects[f"marker_{marker:02d}"]
        if obj.animation_data and obj.animation_data.action:  # not lost in the bank
            points.append((*obj.matrix_world.translation, 1.0))
    curve = bpy.data.curves.new(f"lips_{frame}", "CURVE")
    curve.dimensions, curve.bevel_depth, curve.bevel_resolution = "3D", 0.07, 3
    spline = curve.splines.new("POLY")
    spline.points.add(len(points) - 1)
    spline.points.foreach_set("co", [c for p in points for c in p])
    spline.use_cyclic_u = True
    obj = bpy.data.objects.new(f"lips_{frame}", curve)
    obj.data.materials.append(material(f"lip_{frame}", (0.8, 0.18, 0.2), 0.5))
    scene.collection.objects.link(obj)
    return obj


def render(scene, frame: int, folder: Path) -> np.ndarray:
    outline = lips(scene, frame)
    scene.render.filepath = str(folder / f"{frame}.png")
    bpy.ops.render.render(write_still=True)
    bpy.data.objects.remove(outline)
    rgba = oiio.ImageBuf(scene.render.filepath).get_pixels(oiio.FLOAT)
    return rgba[:, :, :3] * rgba[:, :, 3:] + BACKGROUND * (1 - rgba[:, :, 3:])  # straight alpha


def main() -> None:
    keys = mouth_keys()
    scene = build_scene(keys, "empties")
    dress(scene, keys)
    with tempfile.TemporaryDirectory() as folder:
        strip = np.concatenate([render(scene, f, Path(folder)) for f in pick_frames(keys)], 1)
    out = oiio.ImageBuf(oiio.ImageSpec(strip.shape[1], strip.shape[0], 3, oiio.UINT8))
    out.set_pixels(oiio.ROI(), strip)
    out.write(str(OUT))
    print(f"{OUT}: frames {pick_frames(keys)}, {OUT.stat().st_size} bytes")


if __name__ == "__main__":
    main()
