"""`vtu usd FILE.xml --out word.usda`: the markers as USD, for Maya, Houdini, Blender, Omniverse.

Needs the optional `usd-core` package (`pip install -e .[usd]`). The stage (Y up, like the
rig files and Maya; time codes = scene frames at the file's fps) holds

    /Rig                  Xform, the default prim
    /Rig/markers          Points: time-sampled points and ids, only the markers present
    /Rig/<controller>     Xform per controller: a time-sampled translate (double precision)

A missing marker has no sample on that frame: USD interpolates linearly across the gap, like
the Blender and Maya keys.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vtukit.exports.keys import ExportError, Keys, atomic_path

ROOT = "/Rig"
POINTS = f"{ROOT}/markers"
POINT_WIDTH = 0.2  # display size of a marker, rig units


def _pxr():
    try:
        from pxr import Gf, Sdf, Usd, UsdGeom, Vt
    except ImportError as exc:
        raise ExportError(
            "USD export needs usd-core: pip install -e .[usd] (or -r requirements-extras.txt)"
        ) from exc
    return Gf, Sdf, Usd, UsdGeom, Vt


def build_stage(keys: Keys):
    """An in-memory stage holding `keys`."""
    Gf, Sdf, Usd, UsdGeom, Vt = _pxr()
    stage = Usd.Stage.CreateInMemory()
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    stage.SetFramesPerSecond(keys.fps)
    stage.SetTimeCodesPerSecond(keys.fps)
    stage.SetStartTimeCode(keys.first)
    stage.SetEndTimeCode(keys.last)
    layer = stage.GetRootLayer()
    layer.documentation = f"vtu usd: {keys.source} ({keys.units})"
    root = UsdGeom.Xform.Define(stage, ROOT)
    stage.SetDefaultPrim(root.GetPrim())
    _points(stage, keys, UsdGeom, Vt, Sdf)
    for track in keys.tracks:
        xform = UsdGeom.Xform.Define(stage, f"{ROOT}/{track.name}")
        xform.GetPrim().CreateAttribute("vtu:marker", Sdf.ValueTypeNames.Int).Set(track.marker)
        translate = xform.AddTranslateOp(UsdGeom.XformOp.PrecisionDouble)
        for frame, value in zip(track.frames, track.values, strict=True):
            translate.Set(Gf.Vec3d(*map(float, value)), float(frame))
    return stage


def _points(stage, keys: Keys, UsdGeom, Vt, Sdf) -> None:
    points = UsdGeom.Points.Define(stage, POINTS)
    points.CreateWidthsAttr(Vt.FloatArray([POINT_WIDTH]))
    points.SetWidthsInterpolation(UsdGeom.Tokens.constant)
    positions = points.CreatePointsAttr()
    ids = points.CreateIdsAttr()
    for frame in range(keys.first, keys.last + 1):
        present = [(t.marker, t.values[k]) for t in keys.tracks for k in _at(t.frames, frame)]
        positions.Set(Vt.Vec3fArray([tuple(map(float, v)) for _, v in present]), float(frame))
        ids.Set(Vt.Int64Array([m for m, _ in present]), float(frame))


def _at(frames: np.ndarray, frame: int) -> list[int]:
    k = int(np.searchsorted(frames, frame))
    return [k] if k < len(frames) and frames[k] == frame else []


def write_usd(path: str | Path, keys: Keys) -> None:
    """Write the stage to `path` (.usda text, .usdc / .usd binary), atomically."""
    if Path(path).suffix not in (".usda", ".usdc", ".usd"):
        raise ExportError(f"{path}: a USD file ends in .usda, .usdc or .usd")
    stage = build_stage(keys)
    with atomic_path(path) as tmp:
        if not stage.GetRootLayer().Export(str(tmp)):
            raise ExportError(f"{path}: USD could not write the file")
