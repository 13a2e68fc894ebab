"""Motion XML: schema-valid round trip, missing markers, hostile input, no invalid file on disk."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from vtukit.core.motionxml import (
    HostileXmlError,
    Motion,
    XmlError,
    XsdError,
    read_motion,
    safe_parse,
    validate,
    write_motion,
)

ATTRS = {
    "participant": "P01", "take": "v01_back", "fps": "30", "units": "lip-relative",
    "mode": "orthogonal", "map": "thesis20", "study": "demo",
}  # fmt: skip


def sample_motion(rng: np.random.Generator, n_frames: int = 4) -> Motion:
    ids = (1, 2, 3, 17)
    frames = rng.normal(0.0, 0.1, (n_frames, len(ids), 3))
    status = np.full((n_frames, len(ids)), "seen", dtype="<U7")
    status[1, 2] = "missing"
    frames[1, 2] = np.nan
    status[2, 0] = "filled"
    reproj = rng.uniform(0.0, 1.0, (n_frames, len(ids)))
    reproj[1, 2] = np.nan
    return Motion(
        attrs=dict(ATTRS), ids=ids, frames=frames, status=status,
        source=np.arange(n_frames) + 10, extra={"reproj_px": reproj},
        scale={"width_mm": 51.2, "height_mm": 20.1},
    )  # fmt: skip


def test_round_trip_keeps_values_status_and_header(tmp_path):
    motion = sample_motion(np.random.default_rng(1))
    write_motion(tmp_path / "m.xml", motion)
    back = read_motion(tmp_path / "m.xml")
    assert back.ids == motion.ids
    np.testing.assert_allclose(back.frames, motion.frames, atol=5e-7, equal_nan=True)
    assert (back.status == motion.status).all()
    assert back.source.tolist() == [10, 11, 12, 13]
    np.testing.assert_allclose(back.extra["reproj_px"], motion.extra["reproj_px"], atol=5e-7)
    assert back.attrs["source_start"] == "10" and back.attrs["source_end"] == "13"
    assert back.attrs["markers"] == "4" and back.attrs["kind"] == "take"
    assert back.attrs["from"] == "" and back.scale == {"width_mm": 51.2, "height_mm": 20.1}


def test_missing_marker_has_no_coordinates_and_output_is_deterministic(tmp_path):
    motion = sample_motion(np.random.default_rng(2))
    write_motion(tmp_path / "a.xml", motion)
    write_motion(tmp_path / "b.xml", motion)
    assert (tmp_path / "a.xml").read_bytes() == (tmp_path / "b.xml").read_bytes()
    root = etree.parse(str(tmp_path / "a.xml")).getroot()
    missing = root.find("frame[@id='1']/marker[@id='3']")
    assert missing.get("status") == "missing"
    assert missing.get("x") is None and missing.get("reproj_px") is None
    first = root.find("frame[@id='0']/marker[@id='1']")
    assert list(first.attrib)[:5] == ["id", "x", "y", "z", "status"]
    assert len(first.get("x").split(".")[1]) == 6


def test_a_missing_marker_with_coordinates_or_a_seen_nan_is_refused(tmp_path):
    motion = sample_motion(np.random.default_rng(3))
    motion.frames[0, 0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        write_motion(tmp_path / "m.xml", motion)
    motion = sample_motion(np.random.default_rng(3))
    motion.frames[1, 2] = 0.0
    with pytest.raises(ValueError, match="missing marker carries"):
        write_motion(tmp_path / "m.xml", motion)
    assert not (tmp_path / "m.xml").exists()


def test_a_file_failing_the_schema_is_not_left_behind(tmp_path):
    path = tmp_path / "m.xml"
    write_motion(path, sample_motion(np.random.default_rng(4)))
    bad = sample_motion(np.random.default_rng(4))
    bad.attrs["fps"] = "-30"
    with pytest.raises(XsdError, match=r"m\.xml.*line \d+.*fps"):
        write_motion(path, bad)
    assert not path.exists()  # not even the earlier, now stale file
    assert list(tmp_path.iterdir()) == []  # no temporary file either


def test_validate_names_file_and_line(tmp_path):
    path = tmp_path / "m.xml"
    write_motion(path, sample_motion(np.random.default_rng(5)))
    text = path.read_text().replace('status="filled"', 'status="guessed"')
    path.write_text(text)
    with pytest.raises(XsdError, match=rf"{path.name}: does not match vtu.xsd: line \d+"):
        read_motion(path)


HOSTILE = {
    "external entity": '<?xml version="1.0"?>\n<!DOCTYPE m [<!ENTITY e SYSTEM "file:///etc/passwd">]>'
    "\n<motion>&e;</motion>",
    "billion laughs": '<?xml version="1.0"?>\n<!DOCTYPE l [<!ENTITY a "lol"><!ENTITY b "&a;&a;&a;">'
    '<!ENTITY c "&b;&b;&b;">]>\n<motion>&c;</motion>',
    "external dtd": '<?xml version="1.0"?>\n<!DOCTYPE motion SYSTEM "http://example.com/x.dtd">'
    "\n<motion/>",
}


@pytest.mark.parametrize("kind", sorted(HOSTILE))
def test_hostile_xml_is_rejected_naming_the_file(tmp_path, kind):
    path = tmp_path / "hostile.xml"
    path.write_text(HOSTILE[kind])
    with pytest.raises(HostileXmlError, match=r"hostile\.xml: DTD"):
        safe_parse(path)
    with pytest.raises(HostileXmlError):
        read_motion(path)


def test_hostile_xml_in_utf16_is_rejected_too(tmp_path):
    path = tmp_path / "wide.xml"
    text = HOSTILE["billion laughs"].replace('version="1.0"', 'version="1.0" encoding="UTF-16"')
    path.write_bytes(text.encode("utf-16"))
    with pytest.raises(HostileXmlError, match="wide.xml"):
        safe_parse(path)


def test_malformed_xml_names_file_and_line(tmp_path):
    path = tmp_path / "broken.xml"
    path.write_text("<motion>\n<frame>\n</motion>\n")
    with pytest.raises(XmlError, match=r"broken\.xml: line \d+: malformed"):
        safe_parse(path)


def test_validate_accepts_a_written_tree_and_rejects_a_foreign_root(tmp_path):
    path = tmp_path / "m.xml"
    write_motion(path, sample_motion(np.random.default_rng(6)))
    validate(safe_parse(path), "vtu")
    other = tmp_path / "other.xml"
    other.write_text("<bank/>")
    with pytest.raises(XsdError, match="other.xml"):
        validate(safe_parse(other), "vtu")


def test_schema_file_is_shipped():
    assert (Path(__file__).parent.parent / "schemas" / "vtu.xsd").is_file()


def test_z_has_its_own_status_and_old_files_read_as_before(tmp_path):
    """Issue 10: a marker whose z is unknown keeps its x, y (z_status="missing", no z)."""
    motion = sample_motion(np.random.default_rng(4))
    z_status = motion.status.copy()
    z_status[0, 1], z_status[3, 0] = "missing", "filled"
    motion.frames[0, 1, 2] = np.nan
    motion.z_status = z_status
    motion.scale_source = {"width": "neutral", "depth_left": "near-rest"}
    write_motion(tmp_path / "m.xml", motion)
    text = (tmp_path / "m.xml").read_text()
    assert text.count("z_status=") == 2  # only where it differs from status
    assert 'width_from="neutral"' in text and 'depth_left_from="near-rest"' in text
    back = read_motion(tmp_path / "m.xml")
    assert (back.z_status == z_status).all() and (back.status == motion.status).all()
    assert np.isnan(back.frames[0, 1, 2]) and np.isfinite(back.frames[0, 1, :2]).all()
    assert back.scale_source == motion.scale_source and "width_from" not in back.scale
    # a file written before z_status: z shares status
    motion.z_status, motion.scale_source = None, {}
    motion.frames[0, 1, 2] = 0.5
    write_motion(tmp_path / "old.xml", motion)
    assert "z_status" not in (tmp_path / "old.xml").read_text()
    old = read_motion(tmp_path / "old.xml")
    assert (old.z_statuses() == old.status).all()


def test_a_z_without_its_status_is_refused(tmp_path):
    motion = sample_motion(np.random.default_rng(5))
    motion.frames[0, 1, 2] = np.nan  # z unknown but z_status (= status) says seen
    with pytest.raises(ValueError, match="NaN"):
        write_motion(tmp_path / "m.xml", motion)
    motion.frames[0, 1, 2] = 0.1
    motion.scale_source = {"width": "guess"}
    with pytest.raises(ValueError, match="scale sources"):
        write_motion(tmp_path / "m.xml", motion)
