"""The markers' HSV range: config `hsv`, a participant's override, participant.yaml.

Hue is on OpenCV's scale, H 0-180 (degrees / 2), S and V 0-255; a range whose low hue is above
its high hue wraps through red. No OpenCV here: the workflow reads the range at DAG time (rule
track's params), in every Snakemake process.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from vtukit.core.config import load_participant, schema_default


@dataclass(frozen=True)
class HsvRange:
    """inRange bounds on OpenCV's HSV scale (H 0-180, S, V 0-255); low H > high H wraps."""

    low: tuple[int, int, int]
    high: tuple[int, int, int]

    @property
    def wraps(self) -> bool:
        return self.low[0] > self.high[0]


def hsv_range(
    config: dict, participant: str, participant_yaml: dict | Path | None = None
) -> HsvRange:
    """The participant's range: config "hsv", then config participants[p]["hsv"], then
    participant.yaml "hsv" (each given bound replaces the one before; the last wins)."""
    default = schema_default("hsv")
    low, high = default["low"], default["high"]
    layers = [
        config.get("hsv"),
        (config.get("participants", {}).get(participant) or {}).get("hsv"),
        _participant_hsv(participant_yaml),
    ]
    for layer in layers:
        if layer:
            low = list(layer.get("low", low))
            high = list(layer.get("high", high))
    return HsvRange(_bound(low, "low"), _bound(high, "high"))


def _participant_hsv(participant_yaml: dict | Path | None) -> dict | None:
    if participant_yaml is None:
        return None
    if isinstance(participant_yaml, dict):
        return participant_yaml.get("hsv")
    return load_participant(participant_yaml).get("hsv")


def _bound(values: list, which: str) -> tuple[int, int, int]:
    bound = tuple(int(v) for v in values)
    if len(bound) != 3 or not 0 <= bound[0] <= 180 or not all(0 <= v <= 255 for v in bound[1:]):
        raise ValueError(f"hsv {which} must be [H 0-180, S 0-255, V 0-255], got {values}")
    return bound  # type: ignore[return-value]
