"""Run by tests/test_exports.py in a child process (the test workers never import bpy, which
loads its own copies of libraries the rest of the suite uses): open a .blend, print its scene
settings, location keys, sound strips and, at frame N, the posed bone heads, as one JSON line.

    python tests/blender_dump.py FILE.blend N
"""

import json
import sys

from vtukit.exports.blender import _bpy, location_curves


def keys(owner, prefix: str = "") -> dict[str, list[list[float]]]:
    if not (owner.animation_data and owner.animation_data.action):
        return {}
    curves = location_curves(owner, prefix)
    return {str(axis): [list(p.co) for p in c.keyframe_points] for axis, c in curves.items()}


def dump(path: str, frame: int) -> dict:
    bpy = _bpy()
    bpy.ops.wm.open_mainfile(filepath=path)
    scene = bpy.context.scene
    scene.frame_set(frame)
    objects = {}
    for obj in bpy.data.objects:
        entry = {"type": obj.type, "keys": keys(obj)}
        if obj.type == "ARMATURE":
            entry["bones"] = {
                b.name: {
                    "keys": keys(obj, f'pose.bones["{b.name}"].'),
                    "head_local": list(b.bone.head_local),
                    "posed_head": list(b.head),
                }
                for b in obj.pose.bones
            }
        objects[obj.name] = entry
    fps = scene.render.fps / scene.render.fps_base
    strips = scene.sequence_editor.strips if scene.sequence_editor else []
    sounds = [
        {
            "name": s.name, "type": s.type, "frame_start": s.frame_start,
            "frames": s.frame_final_duration, "file": s.sound.filepath,
            "packed_bytes": s.sound.packed_file.size if s.sound.packed_file else 0,
        }
        for s in strips
    ]  # fmt: skip
    return {
        "fps": fps,
        "range": [scene.frame_start, scene.frame_end],
        "objects": objects,
        "sounds": sounds,
    }


if __name__ == "__main__":
    print("JSON " + json.dumps(dump(sys.argv[1], int(sys.argv[2]))))
