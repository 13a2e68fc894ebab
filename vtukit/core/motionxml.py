"""Motion XML (schemas/vtu.xsd): one hardened parser, XSD validation, atomic writes.

Every XML file the pipeline reads goes through `safe_parse`: no entity expansion, no network, no
DTD loading, no huge trees, and any DTD or entity declaration is refused outright (external
entities and "billion laughs" need one). Every file it writes is validated before it is renamed
into place, so a file that fails its schema never exists on disk.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np
from lxml import etree

from vtukit.core.fsutil import atomic_file

SCHEMA_DIR = Path(__file__).resolve().parents[2] / "schemas"
MAX_BYTES = 256 * 1024 * 1024  # far above any take; a bound on what a hostile file can cost
STATUSES = ("seen", "missing", "filled")
MOTION_ATTRS = (
    "kind", "participant", "take", "fps", "units", "mode", "map", "from", "to",
    "source_start", "source_end", "markers", "study",
)  # fmt: skip
EXTRA_ATTRS = ("x_mm", "y_mm", "z_mm", "reproj_px", "sx", "sy", "sz")
SCALE_ATTRS = ("width_mm", "height_mm", "depth_left_mm", "depth_right_mm")
# How each lip scale was obtained (<scale width_from=... depth_left_from=...>, both modes):
# see vtukit.motion3d.neutral
SCALE_KEYS = ("width", "height", "depth_left", "depth_right")
SCALE_SOURCES = ("neutral", "near-rest", "front-view", "template")


class XmlError(ValueError):
    """An XML file that cannot be read (malformed, wrong shape)."""


class HostileXmlError(XmlError):
    """An XML file with a DTD, entity declarations or other constructs the pipeline refuses."""


class XsdError(XmlError):
    """An XML document that does not match its schema."""


@dataclass
class Motion:
    attrs: dict[str, str]  # the <motion> attributes (all strings)
    ids: tuple[int, ...]  # marker ids in column order
    frames: np.ndarray  # (F, n, 3) float64, NaN where missing
    status: np.ndarray  # (F, n) '<U7': seen | missing | filled, of x and y (and z, see below)
    source: np.ndarray  # (F,) int: frame in the take
    extra: dict[str, np.ndarray] = field(default_factory=dict)  # (F, n) per-marker arrays
    scale: dict[str, float] = field(default_factory=dict)  # optional <scale> attributes
    # (F, n) status of z on its own (None: z shares `status`, as in files before z_status)
    z_status: np.ndarray | None = None
    scale_source: dict[str, str] = field(default_factory=dict)  # how each scale was obtained

    def z_statuses(self) -> np.ndarray:
        """(F, n) the status of each marker's z."""
        return self.status if self.z_status is None else self.z_status


def _parser() -> etree.XMLParser:
    return etree.XMLParser(
        resolve_entities=False,
        no_network=True,
        load_dtd=False,
        dtd_validation=False,
        huge_tree=False,
        remove_comments=True,
        remove_pis=True,
    )


def _refuse_hostile(tree: etree._ElementTree, name: str) -> None:
    docinfo = tree.docinfo
    if docinfo.internalDTD is not None or docinfo.externalDTD is not None or docinfo.doctype:
        raise HostileXmlError(f"{name}: DTD/DOCTYPE declarations are not allowed")
    for node in tree.iter():
        if isinstance(node, etree._Entity):
            raise HostileXmlError(f"{name}: entity reference &{node.name}; is not allowed")


def safe_parse(path: str | Path) -> etree._ElementTree:
    """Parse `path` with the one hardened parser; HostileXmlError / XmlError name the file."""
    path = Path(path)
    data = path.read_bytes()
    if len(data) > MAX_BYTES:
        raise HostileXmlError(f"{path}: {len(data)} bytes is more than the {MAX_BYTES} allowed")
    return _parse_bytes(data, str(path))


def _parse_bytes(data: bytes, name: str) -> etree._ElementTree:
    if b"<!DOCTYPE" in data or b"<!ENTITY" in data:
        raise HostileXmlError(f"{name}: DTD/ENTITY declarations are not allowed")
    try:
        root = etree.fromstring(data, _parser(), base_url=name)
    except etree.XMLSyntaxError as exc:
        raise XmlError(f"{name}: line {exc.lineno}: malformed XML ({exc.msg})") from exc
    tree = root.getroottree()
    _refuse_hostile(tree, name)
    return tree


@cache
def _schema(xsd_name: str) -> etree.XMLSchema:
    path = SCHEMA_DIR / f"{xsd_name}.xsd"
    parser = etree.XMLParser(no_network=True, resolve_entities=False)
    return etree.XMLSchema(etree.parse(str(path), parser))


def validate(tree: etree._ElementTree, xsd_name: str, name: str | None = None) -> None:
    """Check `tree` against schemas/<xsd_name>.xsd; XsdError names the file and line."""
    schema = _schema(xsd_name)
    if schema.validate(tree):
        return
    label = name or tree.docinfo.URL or "<document>"
    errors = "; ".join(f"line {e.line}: {e.message}" for e in list(schema.error_log)[:5])
    raise XsdError(f"{label}: does not match {xsd_name}.xsd: {errors}")


def write_validated(path: str | Path, root: etree._Element, xsd_name: str) -> None:
    """Serialise, re-parse and validate the bytes, then write atomically. On failure no file is
    left at `path` (not even a stale one from an earlier run)."""
    path = Path(path)
    data = etree.tostring(root, xml_declaration=True, encoding="UTF-8", pretty_print=True)
    try:
        validate(_parse_bytes(data, str(path)), xsd_name, str(path))
    except XmlError:
        path.unlink(missing_ok=True)
        raise
    _write_atomic(path, data)


def _write_atomic(path: Path, data: bytes) -> None:
    with atomic_file(path, "wb") as handle:
        handle.write(data)


def fmt(value: float) -> str:
    return f"{value:.6f}"


def _check_motion(motion: Motion) -> None:
    n_frames, n = motion.status.shape
    if motion.frames.shape != (n_frames, n, 3) or len(motion.ids) != n:
        raise ValueError("Motion: frames, status and ids disagree in shape")
    if len(motion.source) != n_frames:
        raise ValueError("Motion: source needs one entry per frame")
    unknown = set(np.unique(motion.status)) - set(STATUSES)
    if unknown:
        raise ValueError(f"Motion: unknown status {sorted(unknown)}")
    z_status = motion.z_statuses()
    if z_status.shape != motion.status.shape:
        raise ValueError("Motion: z_status and status disagree in shape")
    unknown = set(np.unique(z_status)) - set(STATUSES)
    if unknown:
        raise ValueError(f"Motion: unknown z status {sorted(unknown)}")
    xy_finite = np.isfinite(motion.frames[..., :2])
    z_finite = np.isfinite(motion.frames[..., 2])
    missing, z_missing = motion.status == "missing", z_status == "missing"
    if np.any(missing[..., None] & xy_finite) or np.any(z_missing & z_finite):
        raise ValueError("Motion: a missing marker carries coordinates (or a missing z a z)")
    if np.any(~missing & ~xy_finite.all(axis=2)) or np.any(~z_missing & ~z_finite):
        raise ValueError("Motion: a seen/filled marker has a NaN coordinate (mark it missing)")
    bad_source = set(motion.scale_source.values()) - set(SCALE_SOURCES)
    if bad_source or set(motion.scale_source) - set(SCALE_KEYS):
        raise ValueError(f"Motion: unknown scale sources {motion.scale_source}")
    bad = set(motion.extra) - set(EXTRA_ATTRS)
    if bad:
        raise ValueError(f"Motion: unknown extra arrays {sorted(bad)}")


def motion_attrs(motion: Motion) -> dict[str, str]:
    """The <motion> attributes in their fixed order, with defaults for the derivable ones."""
    defaults = {
        "kind": "take", "mode": "", "map": "", "from": "", "to": "", "study": "",
        "markers": str(len(motion.ids)),
        "source_start": str(int(motion.source.min())) if len(motion.source) else "0",
        "source_end": str(int(motion.source.max())) if len(motion.source) else "0",
    }  # fmt: skip
    unknown = set(motion.attrs) - set(MOTION_ATTRS)
    if unknown:
        raise ValueError(f"Motion: unknown attributes {sorted(unknown)}")
    merged = {**defaults, **{k: str(v) for k, v in motion.attrs.items()}}
    missing = [k for k in MOTION_ATTRS if k not in merged]
    if missing:
        raise ValueError(f"Motion: missing attributes {missing}")
    return {k: merged[k] for k in MOTION_ATTRS}


def frame_element(
    parent: etree._Element,
    frame_id: int,
    source: int,
    ids: tuple[int, ...],
    xyz: np.ndarray,
    status: np.ndarray,
    extra: dict[str, np.ndarray],
    z_status: np.ndarray | None = None,
) -> etree._Element:
    """One <frame> of <marker> rows (shared with bank units). `extra` maps name -> (n,) values.
    `z_status` (n,), where it differs from `status`, is written as the marker's z_status."""
    frame = etree.SubElement(parent, "frame", {"id": str(frame_id), "source": str(source)})
    # plain Python values: formatting numpy scalars one by one dominates writing a track
    status = [str(s) for s in status.tolist()]
    z_status = status if z_status is None else [str(s) for s in z_status.tolist()]
    xyz = xyz.tolist()
    columns = [(name, extra[name].tolist()) for name in EXTRA_ATTRS if name in extra]
    for j, marker_id in enumerate(ids):
        attrs = {"id": str(marker_id)}
        if status[j] != "missing":
            attrs["x"], attrs["y"] = f"{xyz[j][0]:.6f}", f"{xyz[j][1]:.6f}"
        if z_status[j] != "missing":
            attrs["z"] = f"{xyz[j][2]:.6f}"
        attrs["status"] = status[j]
        if z_status[j] != status[j]:
            attrs["z_status"] = z_status[j]
        for name, values in columns:
            if math.isfinite(values[j]):
                attrs[name] = f"{values[j]:.6f}"
        etree.SubElement(frame, "marker", attrs)
    return frame


def motion_element(motion: Motion) -> etree._Element:
    _check_motion(motion)
    root = etree.Element("motion", motion_attrs(motion))
    if motion.scale or motion.scale_source:
        scale = {k: fmt(motion.scale[k]) for k in SCALE_ATTRS if k in motion.scale}
        scale.update({f"{k}_from": v for k, v in sorted(motion.scale_source.items())})
        etree.SubElement(root, "scale", scale)
    z_status = motion.z_statuses()
    for f in range(len(motion.source)):
        extra = {name: values[f] for name, values in motion.extra.items()}
        frame_element(
            root, f, int(motion.source[f]), motion.ids, motion.frames[f], motion.status[f],
            extra, z_status[f],
        )  # fmt: skip
    return root


def write_motion(path: str | Path, motion: Motion) -> None:
    """Write `motion` to `path`, validated against schemas/vtu.xsd, atomically (XsdError else)."""
    write_validated(path, motion_element(motion), "vtu")


@dataclass
class Frames:
    """What parse_frames reads of <frame> elements."""

    ids: tuple[int, ...]
    xyz: np.ndarray  # (F, n, 3), NaN where missing
    status: np.ndarray  # (F, n) of x, y
    z_status: np.ndarray  # (F, n) of z (the marker's status where no z_status is written)
    source: np.ndarray  # (F,)
    extra: dict[str, np.ndarray]


def parse_frames(frames: list[etree._Element], name: str) -> Frames:
    """<frame> elements -> their markers' coordinates and statuses (see Frames)."""
    if not frames:
        raise XmlError(f"{name}: no <frame> elements")
    ids = tuple(int(m.get("id")) for m in frames[0].iterfind("marker"))
    xyz = np.full((len(frames), len(ids), 3), np.nan)
    status = np.full((len(frames), len(ids)), "missing", dtype="<U7")
    z_status = status.copy()
    extra: dict[str, np.ndarray] = {}
    for f, frame in enumerate(frames):
        markers = frame.findall("marker")
        if tuple(int(m.get("id")) for m in markers) != ids:
            raise XmlError(f"{name}: line {frame.sourceline}: marker ids differ from frame 0")
        for j, marker in enumerate(markers):
            status[f, j] = marker.get("status")
            z_status[f, j] = marker.get("z_status", status[f, j])
            for axis, key, state in ((0, "x", status), (1, "y", status), (2, "z", z_status)):
                if state[f, j] != "missing":
                    xyz[f, j, axis] = _coordinate(marker, key, name)
            for attr in EXTRA_ATTRS:
                if marker.get(attr) is not None:
                    column = extra.setdefault(attr, np.full(status.shape, np.nan))
                    column[f, j] = float(marker.get(attr))
    source = np.array([int(frame.get("source")) for frame in frames], dtype=int)
    return Frames(ids, xyz, status, z_status, source, extra)


def _coordinate(marker: etree._Element, key: str, name: str) -> float:
    value = marker.get(key)
    if value is None:
        raise XmlError(
            f"{name}: line {marker.sourceline}: marker {marker.get('id')} is "
            f"{marker.get('status')} but has no {key}"
        )
    return float(value)


def read_motion(path: str | Path) -> Motion:
    """Read and validate a motion XML through `safe_parse`."""
    tree = safe_parse(path)
    validate(tree, "vtu", str(path))
    root = tree.getroot()
    parsed = parse_frames(root.findall("frame"), str(path))
    scale_el = root.find("scale")
    attrib = dict(scale_el.attrib) if scale_el is not None else {}
    scale = {k: float(v) for k, v in attrib.items() if not k.endswith("_from")}
    source = {k.removesuffix("_from"): v for k, v in attrib.items() if k.endswith("_from")}
    return Motion(
        attrs=dict(root.attrib), ids=parsed.ids, frames=parsed.xyz, status=parsed.status,
        source=parsed.source, extra=parsed.extra, scale=scale, z_status=parsed.z_status,
        scale_source=source,
    )  # fmt: skip
