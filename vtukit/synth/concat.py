"""The VTU method: one bank unit per viseme transition, joined with blended joints.

Sources, per transition a->b, in order: the primary bank's unit; each fallback bank's unit
(a speaker bank falls back to the merged bank); else an interpolation from the pose the
neighbouring units give viseme a (the previous unit's end, else a's static pose) to the one they
give b (the next unit's start, else b's static pose) along the cosine curve, over the bank's
median unit duration. Every segment records its source and, for a fallback, the primary bank's
coverage reason.

Units are prepared once per bank: a marker missing in some frames of a unit is interpolated
in time (status "filled"); a marker missing in the whole unit takes the line between the static
poses of a and b (filled) or stays missing when no unit of the bank has that marker. x/y and z
are filled each on its own (a unit may carry a marker's x, y with its z missing).

Timing: unit a->b spans viseme a's centre to b's centre. Without a TextGrid each unit keeps its
bank duration divided by `rate`; the centres are accumulated in seconds and rounded to output
frames once (no drift), and each unit is resampled linearly to its span (any fps, no frames
dropped). Adjacent units share their joint frame.

Joints. The end of a->b and the start of b->c both stand for viseme b but come from different
recordings. Rule: (1) position: both units move to the midpoint P of their two joint poses, the
correction spread over the whole unit with a smoothstep weight 3u^2 - 2u^3 (zero slope at both
ends, so it adds no velocity at any joint); (2) velocity: a smooth correction, zero at every viseme
centre and moving only frames within `blend_ms` of a joint, that trades the velocity jump at
the joints (weight `velocity_weight`) against its own curvature (one least-squares solve per
track, so short units between two joints are handled together; see _smooth_joints). Measured at
every joint, before and after: position jump (largest marker distance between the two joint
poses), velocity jump (largest marker difference of the one-sided velocities, units/s) and
acceleration peak (largest second difference within the blend window, units/s^2).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from vtukit.synth.baselines import Dominance, fit_dominance, interpolate, static_poses
from vtukit.vtu.bank import Bank, Transition, Unit

UNIT, FALLBACK_BANK, INTERPOLATION = "unit", "fallback-bank", "interpolation"


class SynthError(ValueError):
    """Synthesis cannot proceed; the message names the bank, viseme or transition."""


@dataclass
class PreparedUnit:
    unit: Unit
    frames: np.ndarray  # (L, n, 3) gaps filled; NaN only for markers no unit of the bank has
    status: np.ndarray  # (L, n)

    @property
    def length(self) -> int:
        return len(self.frames)


@dataclass
class SourceBank:
    """A bank read once and prepared for synthesis."""

    label: str  # e.g. P01, merged, loso_P01, or the file path
    path: str
    bank: Bank
    units: dict[Transition, PreparedUnit] = field(default_factory=dict)
    poses: dict[int, np.ndarray] = field(default_factory=dict)

    @property
    def fps(self) -> float:
        return float(self.bank.attrs["fps"])

    @property
    def map_name(self) -> str:
        return self.bank.attrs["map"]


def prepare_bank(bank: Bank, label: str, path: str) -> SourceBank:
    poses = static_poses(bank.units)
    units = {t: _prepare_unit(u, poses) for t, u in bank.units.items()}
    return SourceBank(label, path, bank, units, poses)


def _prepare_unit(unit: Unit, poses: dict[int, np.ndarray]) -> PreparedUnit:
    frames, status = unit.frames.copy(), unit.status.copy()
    a, b = unit.transition
    line = interpolate(poses[a], poses[b], len(frames), "linear")
    index = np.arange(len(frames))
    for j in range(frames.shape[1]):
        complete = np.isfinite(frames[:, j]).all(axis=1)
        if complete.all():
            continue
        for axes in ([0, 1], [2]):  # x, y (front camera) and z (side cameras) on their own
            present = np.isfinite(frames[:, j, axes]).all(axis=1)
            if present.all():
                continue
            if present.any():
                for axis in axes:
                    frames[:, j, axis] = np.interp(index, index[present], frames[present, j, axis])
            else:
                frames[:, j, axes] = line[:, j, axes]
        gap = ~complete & np.isfinite(frames[:, j]).all(axis=1)
        status[gap, j] = "filled"
    return PreparedUnit(unit, frames, status)


@dataclass
class BankChain:
    """The primary bank and its fallbacks, in the order they are asked."""

    banks: list[SourceBank]

    def __post_init__(self) -> None:
        primary = self.primary
        for other in self.banks[1:]:
            if other.map_name != primary.map_name:
                raise SynthError(
                    f"fallback bank {other.path} uses map {other.map_name!r}, "
                    f"{primary.path} uses {primary.map_name!r}"
                )
        ids = {self.ids_of(b) for b in self.banks if b.bank.units}
        if len(ids) > 1:
            raise SynthError(f"banks {[b.path for b in self.banks]} have different markers")

    @property
    def primary(self) -> SourceBank:
        return self.banks[0]

    @staticmethod
    def ids_of(bank: SourceBank) -> tuple[int, ...]:
        return next(iter(bank.bank.units.values())).ids

    @cached_property
    def ids(self) -> tuple[int, ...]:
        for bank in self.banks:
            if bank.bank.units:
                return self.ids_of(bank)
        count = int(self.primary.bank.attrs.get("markers", "0"))
        if count < 1:
            raise SynthError(f"{self.primary.path}: no unit and no marker count: nothing to say")
        return tuple(range(1, count + 1))

    @property
    def fps(self) -> float:
        return self.primary.fps

    def unit(self, transition: Transition) -> tuple[int, PreparedUnit] | None:
        """(index of the bank in the chain, unit) of the first bank that has the transition."""
        for index, bank in enumerate(self.banks):
            if transition in bank.units:
                return index, bank.units[transition]
        return None

    def pose(self, viseme: int) -> np.ndarray:
        """Static pose: the primary bank's, markers it lacks from the fallbacks."""
        if viseme not in self._poses:
            self._poses[viseme] = self._pose(viseme)
        return self._poses[viseme]

    @cached_property
    def _poses(self) -> dict[int, np.ndarray]:
        return {}

    def _pose(self, viseme: int) -> np.ndarray:
        """NaN where no bank has the marker at that viseme; all NaN (its frames are then
        missing, see `unposed`) when no unit of any bank starts or ends in the viseme."""
        pose = np.full((len(self.ids), 3), np.nan)
        for bank in self.banks:
            if viseme in bank.poses:
                pose = np.where(np.isnan(pose), bank.poses[viseme], pose)
        return pose

    def unposed(self, visemes) -> list[int]:
        return sorted({v for v in visemes if np.isnan(self.pose(v)).all()})

    @cached_property
    def default_duration(self) -> float:
        """Seconds of an interpolated transition: the median unit duration of the first bank
        that has units; one frame when no bank has a unit (the track is then all missing)."""
        for bank in self.banks:
            if bank.units:
                lengths = [u.length for u in bank.units.values()]
                return float(np.median(lengths) - 1) / bank.fps
        return 1.0 / self.fps

    @cached_property
    def dominance(self) -> Dominance:
        bank = next((b for b in self.banks if b.bank.units), None)
        if bank is None:  # no unit to fit on; every target is missing anyway
            return Dominance(theta=1.0, c=1.0, alpha=1.0, rms=0.0, samples=0, fitted=False)
        return fit_dominance(bank.bank.units, bank.poses, bank.fps)


# ---------------------------------------------------------------- planning


@dataclass
class Segment:
    a: int
    b: int
    start: int  # output frame of a's centre
    end: int  # output frame of b's centre (shared with the next segment)
    source: str  # unit | fallback-bank | interpolation
    bank: int | None  # index in the chain
    unit: PreparedUnit | None
    reason: str = ""  # why the primary bank has no unit (first coverage table that says)

    @property
    def length(self) -> int:
        return self.end - self.start + 1


def plan(
    chain: BankChain,
    visemes: tuple[int, ...],
    fps: float,
    rate: float = 1.0,
    centres_s: tuple[float, ...] | None = None,
) -> list[Segment]:
    """One segment per transition with its source and output frame span."""
    sources = [_source(chain, t) for t in zip(visemes[:-1], visemes[1:], strict=True)]
    if centres_s is None:
        durations = [
            (s[2].length - 1) / chain.banks[s[1]].fps if s[2] else chain.default_duration
            for s in sources
        ]
        times = np.concatenate([[0.0], np.cumsum(durations)]) / rate
        frames = _frames(times, fps, strict=False)
    else:
        frames = _frames(np.asarray(centres_s), fps, strict=True)
    return [
        Segment(a, b, frames[k], frames[k + 1], source, bank, unit, reason)
        for k, ((a, b), bank, unit, source, reason) in enumerate(sources)
    ]


def _source(chain: BankChain, transition: Transition):
    found = chain.unit(transition)
    reason = next(
        (b.bank.coverage[transition] for b in chain.banks if transition in b.bank.coverage), ""
    )
    if found is None:
        return transition, None, None, INTERPOLATION, reason or "not in bank"
    index, unit = found
    if index == 0:
        return transition, index, unit, UNIT, ""
    return transition, index, unit, FALLBACK_BANK, reason


def _frames(times: np.ndarray, fps: float, strict: bool) -> list[int]:
    """Centre frames, strictly increasing. With given times (TextGrid) two centres in one frame
    are an error; bank timing at a low fps or a high rate moves a centre on by one frame."""
    frames = [int(np.floor(t * fps + 0.5)) for t in times]
    for k in range(1, len(frames)):
        if frames[k] <= frames[k - 1]:
            if strict:
                raise SynthError(
                    f"viseme centres {times[k - 1]:.4f} s and {times[k]:.4f} s fall in the "
                    f"same frame at {fps:g} fps: raise --fps"
                )
            frames[k] = frames[k - 1] + 1
    return frames


# ---------------------------------------------------------------- the VTU track


@dataclass
class Joint:
    frame: int
    viseme: int
    position_before: float
    position_after: float
    velocity_before: float
    velocity_after: float
    acceleration_before: float
    acceleration_after: float
    window: int  # frames each side of the joint the velocity correction may move


@functools.cache
def _resample_index(n_frames: int, length: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    t = np.linspace(0.0, n_frames - 1, length)
    lo = np.minimum(t.astype(int), n_frames - 2)
    return lo, (t - lo)[:, None, None], np.floor(t + 0.5).astype(int)


def resample_unit(unit: PreparedUnit, length: int) -> tuple[np.ndarray, np.ndarray]:
    """Linear resampling of a prepared unit to `length` frames (status of the nearest frame)."""
    frames = unit.frames
    if length == len(frames):  # the bank's own timing: nothing to resample (never mutated)
        return frames, unit.status
    lo, w, nearest = _resample_index(len(frames), length)
    return frames[lo] + w * (frames[lo + 1] - frames[lo]), unit.status[nearest]


def vtu_track(
    chain: BankChain,
    segments: list[Segment],
    fps: float,
    blend_ms: float,
    velocity_weight: float = 1.0,
) -> tuple[np.ndarray, np.ndarray, list[Joint]]:
    """(F, n, 3) frames, (F, n) status and the measured joints of the concatenation."""
    pieces = [
        resample_unit(s.unit, s.length) if s.unit is not None else (None, None) for s in segments
    ]
    pieces = [_interpolated(chain, segments, pieces, k) for k in range(len(segments))]
    frames = [p[0] for p in pieces]
    raw = _assemble(segments, frames)
    status = _assemble(segments, [p[1] for p in pieces])
    sides = _JointSides(frames)
    track = _assemble(segments, _blend_positions(frames, sides))
    window = max(0, int(np.floor(blend_ms / 1000.0 * fps + 0.5)))
    centres = [s.start for s in segments] + [segments[-1].end]
    _smooth_joints(track, tuple(centres), window, velocity_weight)
    return track, status, _measure(raw, track, sides, segments, window, fps)


class _JointSides:
    """Per joint (stacked): the left unit's last two frames, the right unit's first two, and
    the offsets that move both joint poses to their midpoint (0 where a side has no marker)."""

    def __init__(self, frames: list[np.ndarray]) -> None:
        self.end = np.stack([f[-1] for f in frames[:-1]])
        self.before_end = np.stack([f[-2] for f in frames[:-1]])
        self.start = np.stack([f[0] for f in frames[1:]])
        self.after_start = np.stack([f[1] for f in frames[1:]])
        end_nan, start_nan = np.isnan(self.end), np.isnan(self.start)
        mid = np.where(
            end_nan, self.start, np.where(start_nan, self.end, (self.end + self.start) / 2)
        )
        self.end_offset = np.where(end_nan | np.isnan(mid), 0.0, mid - self.end)
        self.start_offset = np.where(start_nan | np.isnan(mid), 0.0, mid - self.start)


def _interpolated(chain: BankChain, segments, pieces, k: int):
    frames, status = pieces[k]
    if frames is not None:
        return frames, status
    seg = segments[k]
    previous = pieces[k - 1][0] if k > 0 else None
    following = pieces[k + 1][0] if k + 1 < len(pieces) else None
    start = previous[-1] if previous is not None else chain.pose(seg.a)
    end = following[0] if following is not None else chain.pose(seg.b)
    frames = interpolate(start, end, seg.length, "cosine")
    status = np.where(np.isfinite(frames).all(axis=2), "filled", "missing").astype("<U7")
    frames[status == "missing"] = np.nan
    return frames, status


def _assemble(segments: list[Segment], pieces: list[np.ndarray]) -> np.ndarray:
    out = np.empty((segments[-1].end + 1, *pieces[0].shape[1:]), dtype=pieces[0].dtype)
    for seg, piece in zip(segments, pieces, strict=True):
        out[seg.start : seg.end + 1] = piece
    return out


@functools.cache
def _smoothstep(length: int) -> np.ndarray:
    u = np.linspace(0.0, 1.0, length)
    return (u * u * (3.0 - 2.0 * u))[:, None, None]


def _blend_positions(pieces: list[np.ndarray], sides: _JointSides) -> list[np.ndarray]:
    """Move both sides of every joint to the midpoint of their poses (smoothstep-spread)."""
    out = []
    last = len(pieces) - 1
    for k, piece in enumerate(pieces):
        u = _smoothstep(len(piece))
        moved = piece + (1.0 - u) * sides.start_offset[k - 1] if k > 0 else piece
        out.append(moved + u * sides.end_offset[k] if k < last else moved)
    return out


def _smooth_joints(track: np.ndarray, centres: tuple[int, ...], window: int, weight: float) -> None:
    """Shrink the velocity jump at every joint with a smooth correction delta: minimise
    sum ||D2 delta||^2 + weight * sum_joints ||D2 (track + delta)||^2 (D2: second difference;
    at a joint it is the velocity jump), delta free only within `window` frames of a joint and
    zero at every viseme centre, so the centres keep their poses. One small linear solve for
    all marker-axes. weight 1 treats the joint's kink like the correction's own curvature; a
    large weight removes the jump exactly but, between centres 2-3 frames apart, pushes the
    curvature onto the neighbouring frames."""
    if window < 1 or weight <= 0 or len(centres) < 3:
        return
    free, operator = _correction(centres, window, float(weight))
    if free.size:
        values = track.reshape(len(track), -1)
        # NaN (a marker no unit has) zeroed first: BLAS may spread NaN across columns
        values[free] += operator @ np.where(np.isnan(values), 0.0, values)


@functools.lru_cache(maxsize=1024)
def _correction(centres: tuple[int, ...], window: int, weight: float):
    """(free frames, operator): delta[free] = operator @ track, for one timing layout."""
    n_frames, joints = centres[-1] + 1, np.asarray(centres[1:-1])
    fixed = np.ones(n_frames, dtype=bool)
    for c in joints:
        fixed[max(c - window + 1, 0) : c + window] = False
    fixed[list(centres)] = True
    free = np.flatnonzero(~fixed)
    if not free.size:
        return free, None
    a = _second_difference(n_frames, free)  # rows: frames 1..n-2; columns: the free frames
    at_joints = _second_difference(n_frames, np.arange(n_frames))[joints - 1]
    j = a[joints - 1]
    operator = -weight * np.linalg.solve(a.T @ a + weight * j.T @ j, j.T @ at_joints)
    return free, operator


def _second_difference(n_frames: int, columns: np.ndarray) -> np.ndarray:
    """The second-difference operator of an n-frame track (row r: x[r] - 2 x[r+1] + x[r+2]),
    only its `columns`, built without the full matrix."""
    out = np.zeros((n_frames - 2, len(columns)))
    for shift, value in ((0, 1.0), (1, -2.0), (2, 1.0)):
        rows = columns - shift
        ok = (rows >= 0) & (rows < n_frames - 2)
        out[rows[ok], np.flatnonzero(ok)] = value
    return out


def _largest(values: np.ndarray) -> np.ndarray:
    """Largest marker distance per row of (..., n, 3) values (missing markers ignored)."""
    norms = np.sqrt(np.sum(values * values, axis=-1))
    return np.max(np.where(np.isnan(norms), 0.0, norms), axis=-1)


def _measure(raw, track, sides: _JointSides, segments, window: int, fps: float) -> list[Joint]:
    """Jumps at every joint: the raw units (their own joint poses and one-sided velocities)
    against the blended track; acceleration: largest second difference within the window."""
    c = np.array([s.start for s in segments[1:]])
    moved_end, moved_start = sides.end + sides.end_offset, sides.start + sides.start_offset
    v_before = (sides.after_start - sides.start) - (sides.end - sides.before_end)
    v_after = track[c + 1] - 2 * track[c] + track[c - 1]
    jumps = np.stack([sides.end - sides.start, moved_end - moved_start, v_before, v_after])
    position_before, position_after, velocity_before, velocity_after = _largest(jumps)
    velocity_before, velocity_after = velocity_before * fps, velocity_after * fps
    both = np.stack([raw, track])
    peaks = _largest(both[:, 2:] - 2 * both[:, 1:-1] + both[:, :-2]) * fps * fps
    accel_before, accel_after = (_window_peaks(x, c, max(window, 1)) for x in peaks)
    return [
        Joint(
            frame=frame,
            viseme=segments[k + 1].a,
            position_before=float(position_before[k]),
            position_after=float(position_after[k]),
            velocity_before=float(velocity_before[k]),
            velocity_after=float(velocity_after[k]),
            acceleration_before=float(accel_before[k]),
            acceleration_after=float(accel_after[k]),
            window=window,
        )
        for k, frame in enumerate(c.tolist())
    ]


def _window_peaks(peaks: np.ndarray, frames: np.ndarray, span: int) -> np.ndarray:
    """Per joint frame f the largest of `peaks` (row r = frame r + 1) over frames f - span ..
    f + span - 1 that exist: a sliding window over the peaks padded with -inf."""
    padded = np.concatenate([np.full(span + 1, -np.inf), peaks, np.full(span, -np.inf)])
    windows = np.lib.stride_tricks.sliding_window_view(padded, 2 * span + 1)
    return windows[frames].max(axis=1)
