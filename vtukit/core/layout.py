"""The marker layout (config/markers.yaml): ids, names, neutral positions, depth cameras."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from vtukit.core.yamlio import read_yaml


@dataclass(frozen=True)
class MarkerLayout:
    ids: tuple[int, ...]
    names: tuple[str, ...]
    roles: tuple[str, ...]
    depth_from: tuple[str, ...]
    neutral_mm: np.ndarray  # (n, 3), head frame
    radius_mm: float
    colour_bgr: tuple[int, int, int]
    camera_sees: dict[str, tuple[int, ...]]

    @property
    def n(self) -> int:
        return len(self.ids)

    def index_of(self, marker_id: int) -> int:
        return self.ids.index(marker_id)

    def indices(self, role: str) -> list[int]:
        return [i for i, r in enumerate(self.roles) if r == role]

    @property
    def depth_cameras(self) -> list[str]:
        return sorted(set(self.depth_from))

    def depth_rows(self, camera: str, lips_only: bool = False) -> list[int]:
        """Rows of the markers that take their depth from `camera` (lips_only: not the chin)."""
        return [
            i
            for i, c in enumerate(self.depth_from)
            if c == camera and not (lips_only and self.roles[i] == "chin")
        ]

    def half_lip_rows(self, camera: str) -> list[int]:
        """Rows of the lip markers a side camera sees at rest (`cameras.<c>.sees`: commissure
        to the centre column), what its lip depth is measured on; without a `sees` list, the
        lip markers taking their depth from it."""
        if camera not in self.camera_sees:
            return self.depth_rows(camera, lips_only=True)
        sees = set(self.camera_sees[camera])
        return [i for i, m in enumerate(self.ids) if m in sees and self.roles[i] != "chin"]


def load_layout(path: str | Path) -> MarkerLayout:
    path = Path(path)
    data = read_yaml(path)
    try:
        markers = data["markers"]
        layout = MarkerLayout(
            ids=tuple(int(m["id"]) for m in markers),
            names=tuple(str(m["name"]) for m in markers),
            roles=tuple(str(m["role"]) for m in markers),
            depth_from=tuple(str(m["depth_from"]) for m in markers),
            neutral_mm=np.array([m["neutral_mm"] for m in markers], dtype=float),
            radius_mm=float(data["radius_mm"]),
            colour_bgr=tuple(int(c) for c in data["colour_bgr"]),
            camera_sees={
                cam: tuple(int(i) for i in spec["sees"])
                for cam, spec in data.get("cameras", {}).items()
            },
        )
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: malformed marker layout ({exc!r})") from exc
    if layout.neutral_mm.shape != (layout.n, 3):
        raise ValueError(f"{path}: every marker needs neutral_mm: [x, y, z]")
    if len(set(layout.ids)) != layout.n:
        raise ValueError(f"{path}: marker ids are not unique")
    return layout
