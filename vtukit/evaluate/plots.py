"""The report's plots (matplotlib, PNG): the thesis's animation graphs (Figures 5.2-5.21: per
marker x red, y green, z blue over time), synthesized against recorded words, and per
participant QC (tracking, calibration, bank coverage)."""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from vtukit.core.fsutil import atomic_file  # noqa: E402
from vtukit.core.yamlio import read_yaml  # noqa: E402
from vtukit.evaluate.metrics import stretch  # noqa: E402
from vtukit.vtu.bank import Bank  # noqa: E402

AXIS_COLOURS = ("tab:red", "tab:green", "tab:blue")  # x, y, z as in the thesis's graphs
DPI = 80


def save(fig, path: str | Path) -> None:
    """Write a figure atomically; PNG metadata without a date, so reruns are byte-identical."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=DPI, metadata={"Software": None})
    plt.close(fig)
    with atomic_file(path, "wb") as handle:
        handle.write(buffer.getvalue())


def animation_graph(ax, frames: np.ndarray, t: np.ndarray | None = None, **style) -> None:
    """Every marker's x, y, z over time on one axes (red, green, blue)."""
    t = np.arange(len(frames)) if t is None else t
    for axis, colour in enumerate(AXIS_COLOURS):
        ax.plot(t, frames[:, :, axis], color=colour, linewidth=0.8, **style)


def methods_figure(
    word: str,
    recorded: np.ndarray,
    recorded_fps: float,
    synthesized: dict[str, tuple[np.ndarray, float]],
    path: str | Path,
) -> None:
    """One page per word: per method the synthesized curves (solid) against the recording
    (dashed), before the time stretch (seconds) and after it (the recording stretched to the
    synthesized length; the thesis metric compares these)."""
    methods = list(synthesized)
    fig, axes = plt.subplots(len(methods), 2, figsize=(11, 2.2 * len(methods)), squeeze=False)
    for row, method in enumerate(methods):
        frames, fps = synthesized[method]
        before, after = axes[row]
        animation_graph(before, recorded, np.arange(len(recorded)) / recorded_fps, linestyle="--")
        animation_graph(before, frames, np.arange(len(frames)) / fps)
        animation_graph(after, stretch(recorded, len(frames)), linestyle="--")
        animation_graph(after, frames)
        before.set_ylabel(method)
    axes[0, 0].set_title(f"{word}: before the time stretch (s); dashed = recorded")
    axes[0, 1].set_title("after: recording stretched to the synthesized length (frames)")
    fig.tight_layout()
    save(fig, path)


def bank_units_figure(bank: Bank, transitions: Sequence[tuple[int, int]], path: str | Path):
    """Animation graphs of a bank's units (the thesis's Figures 5.2-5.19), one panel each."""
    units = [bank.units[t] for t in transitions if t in bank.units][:24]
    cols = 6
    rows = max(1, -(-len(units) // cols))
    fig, axes = plt.subplots(rows, cols, figsize=(2.2 * cols, 1.8 * rows), squeeze=False)
    for ax in axes.flat:
        ax.set_axis_off()
    for ax, unit in zip(axes.flat, units, strict=False):
        ax.set_axis_on()
        animation_graph(ax, unit.frames)
        ax.set_title(f"{unit.transition[0]}-{unit.transition[1]}", fontsize=8)
        ax.tick_params(labelsize=6)
    name = bank.attrs.get("participant") or bank.attrs.get("kind")
    fig.suptitle(f"bank {name}: units of the evaluated words (x red, y green, z blue)")
    fig.tight_layout()
    save(fig, path)


def qc_figure(
    participant: str,
    qc_summaries: dict[str, Path],
    calibrations: dict[str, Path],
    bank: Bank,
    path: str | Path,
) -> None:
    """Tracking (missing / filled marker-frames per take and camera), calibration
    (reprojection error per view and camera) and bank coverage (why transitions have no unit)."""
    fig, (track_ax, calib_ax, cover_ax) = plt.subplots(1, 3, figsize=(15, 4))
    _tracking_panel(track_ax, qc_summaries)
    _calibration_panel(calib_ax, calibrations)
    _coverage_panel(cover_ax, bank)
    fig.suptitle(f"{participant}: QC")
    fig.tight_layout()
    save(fig, path)


def _tracking_panel(ax, qc_summaries: dict[str, Path]) -> None:
    takes = sorted(qc_summaries)
    missing, filled = np.zeros(len(takes)), np.zeros(len(takes))
    for i, take in enumerate(takes):
        cameras = read_yaml(qc_summaries[take])["cameras"]
        missing[i] = sum(c["missing_total"] for c in cameras.values())
        filled[i] = sum(c["filled_total"] for c in cameras.values())
    x = np.arange(len(takes))
    ax.bar(x, filled, color="tab:orange", label="filled")
    ax.bar(x, missing, bottom=filled, color="tab:red", label="missing")
    ax.set_xticks(x, takes, rotation=90, fontsize=6)
    ax.set_ylabel("marker-frames (all cameras)")
    ax.set_title("tracking: filled and missing per take")
    ax.legend(fontsize=7)


def _calibration_panel(ax, calibrations: dict[str, Path]) -> None:
    for camera, path in sorted(calibrations.items()):
        errors = read_yaml(path).get("per_view_errors") or {}
        ax.plot(range(len(errors)), list(errors.values()), marker="o", linestyle="", label=camera)
    ax.set_xlabel("view (used views, in order)")
    ax.set_ylabel("reprojection error, px")
    ax.set_title("calibration: error per view")
    ax.legend(fontsize=7)


def _coverage_panel(ax, bank: Bank) -> None:
    reasons: dict[str, int] = {"has a unit": len(bank.units)}
    for reason in bank.coverage.values():
        reasons[reason] = reasons.get(reason, 0) + 1
    labels = list(reasons)
    ax.barh(labels, [reasons[k] for k in labels], color="tab:gray")
    ax.set_xlabel("transitions of the viseme map")
    ax.set_title("bank coverage")
