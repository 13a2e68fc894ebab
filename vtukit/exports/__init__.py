"""Rig exports: motion / synthesis XML -> Blender (.blend + glTF), a Maya script, USD."""
