"""VTU banks (schemas/bank.xsd): per speaker, merged across speakers, and leave-one-speaker-out.

Speaker bank: for each transition a->b, every instance the segmentation cut is checked against
`bank.min_seen_fraction` (share of marker-frames not missing); instances below it are kept in
the provenance with used="false". The representative of the remaining instances is, by default,
their medoid under dynamic time warping (DTW): the instance with the smallest summed DTW
distance to the others. A medoid is a real recorded movement (no averaging blur of out-of-phase
gestures) and is robust to one odd instance; ties go to the instance with fewer missing
markers, then to the first by file name. The representative is then time-normalised (linear
resampling) to the median length of the used instances. `bank.representative: mean` instead
resamples every used instance to that length and averages them. x/y and z keep their own
status (`z_status`, as in the motion files): a marker whose z is unknown keeps its x, y.

Coverage: every transition of the map between two different visemes (neutral included) that
has no unit gets a reason, checked in this order: "lost to QC" (recorded, but every instance
failed the missing-marker threshold), "vowel-to-vowel" (never recorded by design), "not in
script" (no capture-script take records it), "not recorded" (the script has it but none of this
participant's takes produced it).

Merged bank: each transition's speaker units resampled to their median length (in frames at the
highest speaker bank frame rate, which the merged bank takes) and averaged per frame and
marker-axis (NaN-aware), with the per-frame standard deviation across speakers as
spread (sx, sy, sz). A leave-one-speaker-out bank merges every speaker bank but one.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from lxml import etree

from vtukit.core import paths
from vtukit.core.config import section_defaults
from vtukit.core.motionxml import (
    Motion,
    XmlError,
    fmt,
    frame_element,
    parse_frames,
    read_motion,
    safe_parse,
    validate,
    write_validated,
)
from vtukit.speech.capture_script import script_transitions
from vtukit.speech.study import script_entries, viseme_map
from vtukit.speech.visemes import VisemeMap
from vtukit.vtu.segment import excluded_takes

Transition = tuple[int, int]
REPRESENTATIVES = ("medoid", "mean")
DEFAULTS = section_defaults("bank")  # schemas/config.schema.yaml
LOST_TO_QC, VOWEL_TO_VOWEL = "lost to QC", "vowel-to-vowel"
NOT_IN_SCRIPT, NOT_RECORDED = "not in script", "not recorded"
_HEADER = ("kind", "participant", "study", "map", "fps", "units", "mode", "markers")


class BankError(ValueError):
    """A bank cannot be built or read; the message names the file."""


@dataclass
class Instance:
    take: str
    k: int
    source_start: int
    source_end: int
    file: str
    seen_fraction: float
    used: bool
    participant: str = ""
    cost: float = math.nan  # summed DTW distance to the other used instances (medoid only)


@dataclass
class Unit:
    transition: Transition
    method: str
    ids: tuple[int, ...]
    frames: np.ndarray  # (L, n, 3), NaN where missing
    status: np.ndarray  # (L, n)
    instances: list[Instance]
    spread: np.ndarray | None = None  # (L, n, 3) std across speakers (merged banks)
    representative: str = ""  # "<take>_<k>" of the medoid; "" for averages
    z_status: np.ndarray | None = None  # (L, n) of z on its own; None: z shares `status`

    def z_statuses(self) -> np.ndarray:
        return self.status if self.z_status is None else self.z_status


@dataclass
class Bank:
    attrs: dict[str, str]  # kind, participant, study, map, fps, units, mode, markers, ...
    units: dict[Transition, Unit]
    coverage: dict[Transition, str] = field(default_factory=dict)  # missing -> reason
    excluded: list[dict[str, str]] = field(default_factory=list)  # {participant, take, reason}


# ---------------------------------------------------------------- settings and targets


def bank_settings(config: dict) -> dict:
    """config `bank` with defaults filled in, checked."""
    settings = {**DEFAULTS, **(config.get("bank") or {})}
    if settings["representative"] not in REPRESENTATIVES:
        raise BankError(f"bank.representative must be one of {REPRESENTATIVES}")
    if not 0.0 <= float(settings["min_seen_fraction"]) <= 1.0:
        raise BankError("bank.min_seen_fraction must be between 0 and 1")
    length = settings["length"]
    if length != "median" and not (isinstance(length, int) and length >= 2):
        raise BankError("bank.length must be 'median' or an integer >= 2")
    return settings


def speaker_bank_path(participant: str) -> str:
    return paths.SPEAKER_BANK.format(participant=participant)


def loso_bank_path(participant: str) -> str:
    return paths.LOSO_BANK.format(participant=participant)


MERGED_BANK = paths.MERGED_BANK


def speaker_banks(config: dict, exclude: str | None = None) -> list[str]:
    """Speaker bank paths of every participant except `exclude` (inputs of merged/loso)."""
    return [speaker_bank_path(p) for p in config["participants"] if p != exclude]


def bank_targets(config: dict) -> list[str]:
    """Every bank the study produces (for rule all)."""
    participants = list(config["participants"])
    return [
        *(speaker_bank_path(p) for p in participants),
        MERGED_BANK,
        *(loso_bank_path(p) for p in participants),
    ]


def map_transitions(vmap: VisemeMap) -> list[Transition]:
    """Every transition between two different visemes of the map (neutral included)."""
    return [(a, b) for a in vmap.ids for b in vmap.ids if a != b]


# ---------------------------------------------------------------- numerics


def seen_fraction(status: np.ndarray) -> float:
    """Share of marker-frames with coordinates (seen or filled)."""
    return float(np.mean(status != "missing")) if status.size else 0.0


def frame_distances(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(La, Lb) RMS distance between frames of (L, n, 3) tracks over the axes both have."""
    diff = a.reshape(len(a), 1, -1) - b.reshape(1, len(b), -1)
    valid = np.isfinite(diff)
    count = valid.sum(axis=2)
    total = np.where(valid, diff * diff, 0.0).sum(axis=2)
    with np.errstate(invalid="ignore", divide="ignore"):
        dist = np.sqrt(total / count)
    if not np.isfinite(dist).any():
        return np.zeros_like(dist)
    # frames sharing no marker: as far apart as the farthest comparable pair
    return np.where(count > 0, dist, np.nanmax(dist))


def dtw_distance(a: np.ndarray, b: np.ndarray) -> float:
    """DTW cost of aligning two tracks (steps 1-0, 0-1, 1-1), divided by La + Lb so that
    long and short units compare fairly."""
    acc = accumulated_cost(frame_distances(a, b))
    return float(acc[-1, -1] / (len(a) + len(b)))


def accumulated_cost(cost: np.ndarray) -> np.ndarray:
    """DTW's (rows + 1, cols + 1) accumulated cost (steps 1-0, 0-1, 1-1; row and column 0 are
    the start: 0 at [0, 0], inf elsewhere)."""
    rows, cols = cost.shape
    acc = np.full((rows + 1, cols + 1), np.inf)
    acc[0, 0] = 0.0
    for i in range(1, rows + 1):
        for j in range(1, cols + 1):
            acc[i, j] = cost[i - 1, j - 1] + min(acc[i - 1, j], acc[i, j - 1], acc[i - 1, j - 1])
    return acc


def medoid(tracks: Sequence[np.ndarray], seen: Sequence[float]) -> tuple[int, list[float]]:
    """Index of the DTW medoid and every track's summed distance to the others."""
    n = len(tracks)
    dist = np.zeros((n, n))
    for i in range(n):
        for j in range(i + 1, n):
            dist[i, j] = dist[j, i] = dtw_distance(tracks[i], tracks[j])
    costs = dist.sum(axis=1)
    best = min(range(n), key=lambda i: (round(costs[i], 12), -seen[i], i))
    return best, [float(c) for c in costs]


def resample(
    frames: np.ndarray, status: np.ndarray, length: int, z_status: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Linear time-normalisation to `length` frames, x/y and z each with its own status
    (`z_status` None: z shares `status`). A value between a missing and a present frame is
    missing; one between two seen frames is seen, otherwise filled. Without x/y, z is missing."""
    z_status = status if z_status is None else z_status
    n_frames = len(frames)
    if n_frames == 1:
        return tuple(np.repeat(a, length, axis=0) for a in (frames, status, z_status))
    t = np.linspace(0.0, n_frames - 1, length)
    lo = np.minimum(np.floor(t).astype(int), n_frames - 2)
    hi = lo + 1
    w = t - lo
    at_lo, at_hi = np.isclose(w, 0.0), np.isclose(w, 1.0)
    with np.errstate(invalid="ignore"):
        out = frames[lo] * (1 - w)[:, None, None] + frames[hi] * w[:, None, None]
    out[at_lo], out[at_hi] = frames[lo[at_lo]], frames[hi[at_hi]]

    def between(values: np.ndarray) -> np.ndarray:
        seen_lo = (values[lo] == "seen") | at_hi[:, None]
        seen_hi = (values[hi] == "seen") | at_lo[:, None]
        return np.where(seen_lo & seen_hi, "seen", "filled").astype("<U7")

    return (out, *_mark_missing(out, between(status), between(z_status)))


def _mark_missing(
    frames: np.ndarray, status: np.ndarray, z_status: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Set (in place) the statuses and coordinates of what has no value: x/y per marker (and
    then its z), z on its own."""
    xy_missing = ~np.isfinite(frames[..., :2]).all(axis=2)
    z_missing = xy_missing | ~np.isfinite(frames[..., 2])
    frames[xy_missing] = np.nan
    frames[..., 2][z_missing] = np.nan
    status[xy_missing] = "missing"
    z_status[z_missing] = "missing"
    return status, z_status


def average(
    tracks: Sequence[tuple[np.ndarray, np.ndarray, np.ndarray]],
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """NaN-aware mean and std (ddof 0) of equal-length (frames, status, z_status) tracks, and
    the statuses of the mean, x/y and z each: missing where no track has the value, seen where
    every track saw it, else filled."""
    stack = np.stack([f for f, _, _ in tracks])  # (S, L, n, 3)
    present = np.isfinite(stack)
    count = present.sum(axis=0)
    safe = np.where(present, stack, 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = safe.sum(axis=0) / count
        var = np.where(present, (safe - mean) ** 2, 0.0).sum(axis=0) / count

    def all_seen(k: int) -> np.ndarray:
        seen = np.stack([t[k] == "seen" for t in tracks]).all(axis=0)
        return np.where(seen, "seen", "filled").astype("<U7")

    status, z_status = _mark_missing(mean, all_seen(1), all_seen(2))
    var[~np.isfinite(mean)] = np.nan
    return mean, np.sqrt(var), status, z_status


def target_length(lengths: Iterable[float], setting: str | int) -> int:
    if setting != "median":
        return int(setting)
    return max(2, math.floor(float(np.median(list(lengths))) + 0.5))


# ---------------------------------------------------------------- speaker bank


def instance_of(path: Path, motion: Motion, min_seen: float) -> Instance:
    seen = seen_fraction(motion.status)
    return Instance(
        take=motion.attrs["take"],
        k=int(path.stem.rsplit("_", 1)[1]),
        source_start=int(motion.attrs["source_start"]),
        source_end=int(motion.attrs["source_end"]),
        file=str(path),
        seen_fraction=seen,
        used=seen >= min_seen,
        participant=motion.attrs.get("participant", ""),
    )


def speaker_unit(
    transition: Transition, vtus: Sequence[tuple[Path, Motion]], settings: dict
) -> Unit | None:
    """The representative unit of one transition, or None when every instance failed QC."""
    min_seen = float(settings["min_seen_fraction"])
    instances = [instance_of(path, motion, min_seen) for path, motion in vtus]
    used = [(inst, motion) for inst, (_, motion) in zip(instances, vtus, strict=True) if inst.used]
    if not used:
        return None
    length = target_length((len(m.source) for _, m in used), settings["length"])
    ids = used[0][1].ids
    if settings["representative"] == "mean":
        resampled = [resample(m.frames, m.status, length, m.z_status) for _, m in used]
        mean, _, status, z_status = average(resampled)
        return Unit(transition, "mean", ids, mean, status, instances, z_status=z_status)
    best, costs = medoid([m.frames for _, m in used], [i.seen_fraction for i, _ in used])
    for (inst, _), cost in zip(used, costs, strict=True):
        inst.cost = cost
    chosen_inst, chosen = used[best]
    frames, status, z_status = resample(chosen.frames, chosen.status, length, chosen.z_status)
    name = f"{chosen_inst.take}_{chosen_inst.k}"
    return Unit(transition, "dtw-medoid", ids, frames, status, instances, None, name, z_status)


def read_vtus(vtu_dir: str | Path) -> dict[Transition, list[tuple[Path, Motion]]]:
    """Every VTU file under <vtu_dir>/<from>-<to>/, grouped by transition, sorted by name."""
    grouped: dict[Transition, list[tuple[Path, Motion]]] = {}
    for path in sorted(Path(vtu_dir).glob("*-*/*.xml")):
        motion = read_motion(path)
        transition = (int(motion.attrs["from"]), int(motion.attrs["to"]))
        if path.parent.name != f"{transition[0]}-{transition[1]}":
            raise BankError(f"{path}: from/to {transition} disagree with its folder")
        grouped.setdefault(transition, []).append((path, motion))
    return grouped


def coverage(
    vmap: VisemeMap,
    have: set[Transition],
    recorded: set[Transition],
    in_script: set[Transition],
) -> dict[Transition, str]:
    """Reason for every map transition without a unit (see the module docstring)."""
    reasons = {}
    for a, b in map_transitions(vmap):
        if (a, b) in have:
            continue
        if (a, b) in recorded:
            reasons[a, b] = LOST_TO_QC
        elif vmap.is_vowel(a) and vmap.is_vowel(b):
            reasons[a, b] = VOWEL_TO_VOWEL
        elif (a, b) not in in_script:
            reasons[a, b] = NOT_IN_SCRIPT
        else:
            reasons[a, b] = NOT_RECORDED
    return reasons


def build_speaker_bank(vtu_dir: str | Path, config: dict, participant: str) -> Bank:
    settings = bank_settings(config)
    vmap = viseme_map(config)
    grouped = read_vtus(vtu_dir)
    units = {}
    for transition, vtus in sorted(grouped.items()):
        unit = speaker_unit(transition, vtus, settings)
        if unit is not None:
            units[transition] = unit
    in_script = script_transitions(script_entries(config), vmap)
    first = next((m for vtus in grouped.values() for _, m in vtus), None)
    attrs = _header(config, "speaker", participant, vmap, first)
    attrs.update(method=_method(settings), min_seen_fraction=fmt(settings["min_seen_fraction"]))
    attrs["participants"] = participant
    excluded = [
        {"participant": participant, "take": item["take"], "reason": "; ".join(item["problems"])}
        for item in excluded_takes(vtu_dir)
    ]
    return Bank(attrs, units, coverage(vmap, set(units), set(grouped), in_script), excluded)


def _method(settings: dict) -> str:
    return "dtw-medoid" if settings["representative"] == "medoid" else "mean"


def _header(
    config: dict, kind: str, participant: str, vmap: VisemeMap, motion: Motion | None
) -> dict[str, str]:
    source = motion.attrs if motion is not None else {}
    return {
        "kind": kind,
        "participant": participant,
        "study": str(config.get("study", "")),
        "map": vmap.name,
        "fps": source.get("fps", str(config["fps"])),
        "units": source.get("units", "lip-relative"),
        "mode": source.get("mode", ""),
        "markers": source.get("markers", "0"),
    }


# ---------------------------------------------------------------- merged banks


def merge_banks(
    banks: Sequence[Bank], config: dict, kind: str = "merged", held_out: str = ""
) -> Bank:
    """Average the speaker banks' units per transition (see the module docstring)."""
    settings = bank_settings(config)
    vmap = viseme_map(config)
    by_transition: dict[Transition, list[tuple[Bank, Unit]]] = {}
    for bank in banks:
        for transition, unit in bank.units.items():
            by_transition.setdefault(transition, []).append((bank, unit))
    fps = max((bank.attrs["fps"] for bank in banks), key=float, default=None)
    units = {
        t: _merged_unit(t, pairs, settings, float(fps))
        for t, pairs in sorted(by_transition.items())
    }
    lost = {t for bank in banks for t, reason in bank.coverage.items() if reason == LOST_TO_QC}
    in_script = script_transitions(script_entries(config), vmap)
    attrs = dict(banks[0].attrs) if banks else _header(config, kind, held_out, vmap, None)
    if fps is not None:
        attrs["fps"] = fps
    attrs.update(kind=kind, participant=held_out, method="mean-of-speakers")
    attrs["min_seen_fraction"] = fmt(settings["min_seen_fraction"])
    attrs["participants"] = " ".join(b.attrs["participant"] for b in banks)
    excluded = [item for bank in banks for item in bank.excluded]
    return Bank(attrs, units, coverage(vmap, set(units), set(units) | lost, in_script), excluded)


def _merged_unit(
    transition: Transition, pairs: list[tuple[Bank, Unit]], settings: dict, fps: float
) -> Unit:
    """The speakers' units averaged at `fps` (the fastest speaker bank's): each unit's length
    counts in frames at that rate ((n - 1) / fps seconds: units share their end frames), so
    speakers recorded at 30 and 60 fps keep their durations."""
    lengths = ((len(u.frames) - 1) * fps / float(bank.attrs["fps"]) + 1 for bank, u in pairs)
    length = target_length(lengths, settings["length"])
    resampled = [resample(u.frames, u.status, length, u.z_status) for _, u in pairs]
    mean, std, status, z_status = average(resampled)
    instances = [_speaker_instance(bank, unit) for bank, unit in pairs]
    ids = pairs[0][1].ids
    if any(unit.ids != ids for _, unit in pairs):
        speakers = [bank.attrs["participant"] for bank, _ in pairs]
        raise BankError(f"transition {transition}: speakers {speakers} have different markers")
    return Unit(
        transition, "mean-of-speakers", ids, mean, status, instances, std, z_status=z_status
    )


def _speaker_instance(bank: Bank, unit: Unit) -> Instance:
    """A speaker's unit as provenance of a merged unit: its representative (or first) instance."""
    used = [i for i in unit.instances if i.used]
    chosen = next((i for i in used if f"{i.take}_{i.k}" == unit.representative), used[0])
    participant = bank.attrs["participant"]
    return Instance(
        take=chosen.take,
        k=chosen.k,
        source_start=chosen.source_start,
        source_end=chosen.source_end,
        file=speaker_bank_path(participant),
        seen_fraction=seen_fraction(unit.status),
        used=True,
        participant=participant,
    )


# ---------------------------------------------------------------- XML


def bank_element(bank: Bank) -> etree._Element:
    root = etree.Element("bank", _bank_attrs(bank))
    for transition in sorted(bank.units):
        _unit_element(root, bank.units[transition])
    table = etree.SubElement(
        root,
        "coverage",
        {"units": str(len(bank.units)), "missing": str(len(bank.coverage))},
    )
    for (a, b), reason in sorted(bank.coverage.items()):
        etree.SubElement(table, "missing", {"from": str(a), "to": str(b), "reason": reason})
    for item in bank.excluded:  # takes left out as bad (quality.on_bad_take: skip)
        keys = ("participant", "take", "reason")
        etree.SubElement(root, "excluded", {key: str(item[key]) for key in keys})
    return root


def _bank_attrs(bank: Bank) -> dict[str, str]:
    order = (*_HEADER, "method", "min_seen_fraction", "participants")
    return {key: str(bank.attrs.get(key, "")) for key in order}


def _unit_element(root: etree._Element, unit: Unit) -> None:
    a, b = unit.transition
    element = etree.SubElement(
        root,
        "unit",
        {
            "from": str(a),
            "to": str(b),
            "method": unit.method,
            "frames": str(len(unit.frames)),
            "instances": str(len(unit.instances)),
            "used": str(sum(i.used for i in unit.instances)),
            "representative": unit.representative,
        },
    )
    for inst in unit.instances:
        etree.SubElement(element, "instance", _instance_attrs(inst))
    z_status = unit.z_statuses()
    for f in range(len(unit.frames)):
        extra = {}
        if unit.spread is not None:
            extra = {name: unit.spread[f, :, axis] for axis, name in enumerate(("sx", "sy", "sz"))}
        frame = frame_element(
            element, f, f, unit.ids, unit.frames[f], unit.status[f], extra, z_status[f]
        )
        del frame.attrib["source"]  # a bank frame is time-normalised: no take frame behind it


def _instance_attrs(inst: Instance) -> dict[str, str]:
    attrs = {
        "participant": inst.participant,
        "take": inst.take,
        "k": str(inst.k),
        "source_start": str(inst.source_start),
        "source_end": str(inst.source_end),
        "file": inst.file,
        "seen_fraction": fmt(inst.seen_fraction),
        "used": "true" if inst.used else "false",
    }
    if math.isfinite(inst.cost):
        attrs["dtw_cost"] = fmt(inst.cost)
    return attrs


def write_bank(path: str | Path, bank: Bank) -> None:
    """Write `bank`, validated against schemas/bank.xsd, atomically (XsdError else)."""
    write_validated(path, bank_element(bank), "bank")


def read_bank(path: str | Path) -> Bank:
    """Read and validate a bank XML through the hardened parser."""
    tree = safe_parse(path)
    validate(tree, "bank", str(path))
    root = tree.getroot()
    units = {}
    for element in root.iterfind("unit"):
        unit = _read_unit(element, str(path))
        units[unit.transition] = unit
    reasons = {
        (int(m.get("from")), int(m.get("to"))): m.get("reason")
        for m in root.iterfind("coverage/missing")
    }
    excluded = [dict(e.attrib) for e in root.iterfind("excluded")]
    return Bank(dict(root.attrib), units, reasons, excluded)


def _read_unit(element: etree._Element, name: str) -> Unit:
    frames = element.findall("frame")
    for frame in frames:
        frame.set("source", frame.get("id"))  # parse_frames expects the motion frame shape
    try:
        parsed = parse_frames(frames, name)
    except XmlError as exc:
        raise BankError(str(exc)) from None
    ids, xyz, status, extra = parsed.ids, parsed.xyz, parsed.status, parsed.extra
    spread = None
    if {"sx", "sy", "sz"} <= set(extra):
        spread = np.stack([extra["sx"], extra["sy"], extra["sz"]], axis=2)
    instances = [
        Instance(
            take=i.get("take"),
            k=int(i.get("k")),
            source_start=int(i.get("source_start")),
            source_end=int(i.get("source_end")),
            file=i.get("file"),
            seen_fraction=float(i.get("seen_fraction")),
            used=i.get("used") == "true",
            participant=i.get("participant", ""),
            cost=float(i.get("dtw_cost", "nan")),
        )
        for i in element.iterfind("instance")
    ]
    return Unit(
        transition=(int(element.get("from")), int(element.get("to"))),
        method=element.get("method"),
        ids=ids,
        frames=xyz,
        status=status,
        instances=instances,
        spread=spread,
        representative=element.get("representative", ""),
        z_status=parsed.z_status,
    )
