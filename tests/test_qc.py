"""QC: thesis colours, overlays, contact sheet, take summary."""

from __future__ import annotations

import json

import numpy as np
import yaml

from vtukit.capture.qc import ContactSheet, FrameLog, draw_overlay, marker_colours, summarise_take
from vtukit.capture.tracks import FrameResult


def test_colours_run_red_to_violet_then_white_then_black():
    colours = marker_colours(list(range(1, 18)))
    assert colours[1] == (0, 0, 255)  # red (BGR)
    assert colours[16] == (255, 255, 255) and colours[17] == (0, 0, 0)
    assert colours[15][0] > colours[15][1]  # violet: blue dominant
    assert len(set(colours.values())) == 17


def test_overlay_draws_seen_markers_in_their_colour():
    image = np.full((60, 60, 3), 90, np.uint8)
    result = FrameResult(
        0,
        np.array([[20.0, 30.0], [np.nan, np.nan]]),
        np.array([9.0, np.nan]),
        ["seen", "missing"],
        np.array([[20.0, 30.0], [40.0, 40.0]]),
        1,
    )
    out = draw_overlay(image, result, (1, 17), tuple(range(1, 18)))
    assert tuple(out[30, 20]) == (0, 0, 255)
    assert (out != 90).any(axis=2)[36:44, 36:44].any()  # the missing marker's cross


def test_contact_sheet_memory_stays_bounded():
    sheet = ContactSheet(thumb_width=16, max_tiles=4, columns=2)
    for n in range(40):
        sheet.offer(np.full((32, 32, 3), n, np.uint8))
    assert len(sheet.tiles) <= 4 and sheet.image().shape[1] == 32


def test_take_summary(tmp_path):
    qc = tmp_path / "front"
    qc.mkdir()
    stats = {
        "camera": "front",
        "markers": [1, 2],
        "frames": 2,
        "seen": {"1": 2, "2": 1},
        "missing": {"2": 1},
        "filled": {},
        "merged_blobs": 0,
        "wrong_blob_count": [{"frame": 1, "blobs": 1, "expected": 2}],
        "unreadable": [],
        "seed": {"method": "template"},
    }
    (qc / "track.json").write_text(json.dumps(stats))
    with (qc / "frames.csv").open("w") as handle:
        log = FrameLog(handle, (1, 2))
        for f, status in enumerate([["seen", "seen"], ["seen", "missing"]]):
            log.add(FrameResult(f, np.zeros((2, 2)), np.zeros(2), status, np.zeros((2, 2)), 2 - f))
    summarise_take({"front": qc}, tmp_path / "s.yaml", tmp_path / "s.csv")
    summary = yaml.safe_load((tmp_path / "s.yaml").read_text())["cameras"]["front"]
    assert summary["missing_per_marker"] == {2: 1} and summary["frames_with_wrong_blob_count"] == 1
    assert (tmp_path / "s.csv").read_text().splitlines()[2] == "front,1,1,2,2,,0"
