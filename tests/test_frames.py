"""Frame input: folders of PNG/JPEG/TIFF/EXR, videos, truncated files, camera sources."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from vtukit.capture.framefiles import (
    FrameError,
    camera_source,
    list_frames,
    numbering_problem,
    take_frames,
)
from vtukit.capture.frames import iter_frames, read_frame, write_frame
from vtukit.core.config import PROJECT_DIR


def _image(rng: np.random.Generator, h: int = 24, w: int = 32) -> np.ndarray:
    return rng.random((h, w, 3)).astype(np.float32)


def test_png_folder_streams_in_name_order(tmp_path):
    rng = np.random.default_rng(0)
    images = [_image(rng) for _ in range(3)]
    for k, image in enumerate(images):
        write_frame(tmp_path / f"{k:06d}", image, "png")
    frames = list(iter_frames(tmp_path))
    assert [(i, n, e) for i, n, _, e in frames] == [
        (0, "000000", None),
        (1, "000001", None),
        (2, "000002", None),
    ]
    for (_, _, bgr, _), image in zip(frames, images, strict=True):
        assert bgr.dtype == np.uint8 and bgr.shape == (24, 32, 3)
        assert np.array_equal(bgr, np.round(image * 255).astype(np.uint8))


def test_truncated_png_is_an_error_entry_not_an_exception(tmp_path):
    rng = np.random.default_rng(1)
    for k in range(3):
        write_frame(tmp_path / f"{k:06d}", _image(rng, 64, 64), "png")
    broken = tmp_path / "000001.png"
    broken.write_bytes(broken.read_bytes()[: broken.stat().st_size // 2])
    frames = list(iter_frames(tmp_path))
    assert len(frames) == 3
    index, name, bgr, error = frames[1]
    assert (index, name, bgr) == (1, "000001", None)
    assert "000001.png" in error and "frame 1" in error
    assert frames[0][2] is not None and frames[2][2] is not None
    with pytest.raises(FrameError, match="000001.png"):
        read_frame(broken)


def test_truncated_jpeg_is_caught(tmp_path):
    path = write_frame(tmp_path / "a", _image(np.random.default_rng(2), 64, 64), "jpg")
    path.write_bytes(path.read_bytes()[:-200])
    with pytest.raises(FrameError, match="truncated JPEG"):
        read_frame(path)


def test_garbage_file_is_an_error_entry(tmp_path):
    (tmp_path / "000000.png").write_bytes(b"not a png at all" + b"IEND\xaeB`\x82")
    [(_, _, bgr, error)] = list(iter_frames(tmp_path))
    assert bgr is None and "000000.png" in error


def test_tiff16_is_scaled_to_8_bit(tmp_path):
    image = _image(np.random.default_rng(3))
    path = write_frame(tmp_path / "000000", image, "tiff16")
    bgr = read_frame(path)
    sixteen = np.round(image * 65535.0)
    expected = np.round(sixteen / 65535.0 * 255.0)
    assert bgr.dtype == np.uint8 and bgr.shape == image.shape
    assert np.abs(bgr.astype(int) - expected).max() <= 1


def test_float_exr_is_clipped_then_scaled(tmp_path):
    import OpenImageIO as oiio

    rgb = np.zeros((4, 6, 3), np.float32)
    rgb[0] = 2.5  # above 1: saturates
    rgb[1] = -0.5  # below 0: black
    rgb[2] = [0.5, 0.25, 1.0]
    path = tmp_path / "000000.exr"
    out = oiio.ImageOutput.create(str(path))
    assert out.open(str(path), oiio.ImageSpec(6, 4, 3, oiio.FLOAT))
    assert out.write_image(rgb)
    out.close()
    [(_, _, bgr, error)] = list(iter_frames(tmp_path))
    assert error is None
    assert np.all(bgr[0] == 255) and np.all(bgr[1] == 0)
    assert tuple(bgr[2, 0]) == (255, 64, 128)  # BGR of RGB (0.5, 0.25, 1.0)


def _write_video(path: Path, frames: list[np.ndarray]) -> None:
    h, w = frames[0].shape[:2]
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 30.0, (w, h))
    assert writer.isOpened()
    for frame in frames:
        writer.write(frame)
    writer.release()


def test_video_source_is_read_frame_by_frame(tmp_path):
    frames = []
    for k in range(5):
        frame = np.full((48, 64, 3), 40, np.uint8)
        cv2.circle(frame, (10 + 8 * k, 24), 5, (200, 60, 20), -1)
        frames.append(frame)
    _write_video(tmp_path / "front.avi", frames)
    source = camera_source(tmp_path, "front")
    assert source == tmp_path / "front.avi"
    read = list(iter_frames(source))
    assert [i for i, *_ in read] == list(range(5))
    for (_, _, bgr, error), frame in zip(read, frames, strict=True):
        assert error is None and bgr.shape == frame.shape and bgr.dtype == np.uint8
        assert np.abs(bgr.astype(int) - frame).mean() < 4  # MJPG is lossy


def test_camera_source_prefers_the_folder_and_names_a_missing_path(tmp_path):
    (tmp_path / "left").mkdir()
    assert camera_source(tmp_path, "left") == tmp_path / "left"
    with pytest.raises(FileNotFoundError, match=str(tmp_path / "right")):
        camera_source(tmp_path, "right")
    with pytest.raises(FileNotFoundError, match="nowhere"):
        list(iter_frames(tmp_path / "nowhere"))


def test_list_frames_ignores_other_files(tmp_path):
    write_frame(tmp_path / "000001", _image(np.random.default_rng(4)), "jpg")
    write_frame(tmp_path / "000000", _image(np.random.default_rng(5)), "png")
    (tmp_path / "notes.txt").write_text("x")
    assert [p.name for p in list_frames(tmp_path)] == ["000000.png", "000001.jpg"]


def test_unpadded_frames_stream_in_natural_order(tmp_path):
    """frame_2 before frame_10 (text order would read 0, 1, 10, 11, 2, ...)."""
    rng = np.random.default_rng(6)
    images = [_image(rng, 8, 8) for _ in range(12)]
    for k, image in enumerate(images):
        write_frame(tmp_path / f"frame_{k}", image, "png")
    frames = list(iter_frames(tmp_path))
    assert [n for _, n, _, _ in frames] == [f"frame_{k}" for k in range(12)]
    for (_, _, bgr, _), image in zip(frames, images, strict=True):
        assert np.array_equal(bgr, np.round(image * 255).astype(np.uint8))


def test_hidden_files_are_never_frames(tmp_path):
    write_frame(tmp_path / "frame_0001", _image(np.random.default_rng(7)), "png")
    (tmp_path / "._frame_0001.png").write_bytes(b"\x00\x05\x16\x07 mac resource fork")
    (tmp_path / ".DS_Store").write_bytes(b"\x00\x00\x00\x01Bud1")
    (tmp_path / ".frame_0002.png").write_bytes(b"editor temporary")
    assert [p.name for p in list_frames(tmp_path)] == ["frame_0001.png"]
    assert [n for _, n, _, e in iter_frames(tmp_path) if e is None] == ["frame_0001"]


@pytest.mark.parametrize(
    ("stems", "problem"),
    [
        (["frame_01", "frame_2", "frame_10"], "mixed-width frame numbers"),
        (["frame_001", "frame_02"], "mixed-width frame numbers"),
        (["frame_0", "frame_0002"], "mixed-width frame numbers"),
        (["frame_1", "frame_01"], "carry the same number"),
        (["frame_0001", "img_0002"], "2 patterns"),
        (["neutral", "open"], "no frame number"),
        (["img_1", "img_2", "img_4", "img_5"], r"jump from 2 to 4 \(img_2, img_4\).*dropped frame"),
    ],
)
def test_ambiguous_numbering_is_refused(tmp_path, stems, problem):
    for stem in stems:
        write_frame(tmp_path / stem, _image(np.random.default_rng(8), 4, 4), "png")
    with pytest.raises(FrameError, match=problem) as info:
        take_frames(tmp_path)
    assert str(tmp_path) in str(info.value)


def test_consistent_numbering_is_accepted():
    assert numbering_problem([f"f{k:03d}" for k in range(1001)]) is None  # f999 then f1000
    assert numbering_problem([f"cam1_frame_{k}" for k in range(20)]) is None
    assert numbering_problem(["000000", "000001"]) is None
    assert numbering_problem([f"img_{k}" for k in range(1, 121)]) is None  # 1-based, unpadded
    assert numbering_problem([f"f{k:04d}" for k in range(100, 140, 2)]) is None  # every 2nd
    stamps = [f"frame_{1702650000000 + round(k * 1000 / 60)}" for k in range(30)]  # 16, 17 ms
    assert numbering_problem(stamps) is None
    # the counter before a constant number: before, "frame names follow 29 patterns"
    assert numbering_problem([f"{k:04d}_cam2" for k in range(1, 30)]) is None
    assert numbering_problem([f"frame{k}_2026" for k in range(1, 30)]) is None
    assert "jump from 6 to 8" in numbering_problem([f"{k:04d}_cam2" for k in range(9) if k != 7])


def test_the_workflow_imports_no_opencv_at_dag_time():
    """Every Snakemake process (each cluster job too) runs the rule files' vtukit imports:
    OpenCV (~0.14 s, ~19 MB) waits for the jobs that decode or triangulate."""
    rule_files = [PROJECT_DIR / "Snakefile", *(PROJECT_DIR / "workflow/rules").glob("*.smk")]
    pattern = re.compile(r"^from (vtukit[\w.]*) import \(?\s*(\w+)", re.M)
    imports = sorted(
        {
            f"from {m} import {name}"
            for f in rule_files
            for m, name in pattern.findall(f.read_text())
        }
    )
    assert "from vtukit.intake import check" in imports and len(imports) > 10
    probe = "import sys\n" + "\n".join(imports) + "\nprint('cv2' in sys.modules)"
    result = subprocess.run(
        [sys.executable, "-c", probe], cwd=PROJECT_DIR, capture_output=True, text=True, check=True
    )
    assert result.stdout.strip() == "False"


def _damaged_jpegs(tmp_path) -> tuple[Path, list[Path]]:
    """A JPEG frame and two copies damaged in the middle of the scan (end marker kept)."""
    image = cv2.GaussianBlur(_image(np.random.default_rng(9), 240, 320), (0, 0), 3)
    good = write_frame(tmp_path / "000000", image, "jpg", jpeg_quality=90)
    data = good.read_bytes()
    zeroed = bytearray(data)
    zeroed[len(data) // 3 : len(data) // 3 + len(data) // 4] = bytes(len(data) // 4)
    flipped = bytearray(data)
    for k in range(len(data) // 2, len(data) // 2 + 400):
        flipped[k] ^= 0x5A
    damaged = [tmp_path / "000001.jpg", tmp_path / "000002.jpg"]
    for path, content in zip(damaged, (zeroed, flipped), strict=True):
        path.write_bytes(bytes(content))
    return good, damaged


def test_jpeg_damaged_mid_scan_is_an_unreadable_frame(tmp_path):
    """libjpeg decodes such a file anyway (OpenCV returns an image, partly grey or shifted:
    markers were reported seen up to 42 px off); the frame is unreadable instead."""
    good, damaged = _damaged_jpegs(tmp_path)
    for path in damaged:
        silently = cv2.imdecode(np.frombuffer(path.read_bytes(), np.uint8), cv2.IMREAD_COLOR)
        assert silently is not None and silently.shape == (240, 320, 3)
        with pytest.raises(FrameError, match=rf"{path.name}: damaged JPEG data \(Corrupt JPEG"):
            read_frame(path)
        assert read_frame(good).shape == (240, 320, 3)  # the warning is not carried over
    frames = list(iter_frames(tmp_path))
    assert frames[0][2] is not None and frames[0][3] is None
    for index, name, bgr, error in frames[1:]:
        assert bgr is None and f"frame {index}" in error and f"{name}.jpg" in error


def test_jpeg_with_junk_before_its_end_marker_reads_as_it_is(tmp_path, capfd):
    """Some webcams write a few bytes between the scan and EOI: nothing is lost."""
    good = write_frame(tmp_path / "a", _image(np.random.default_rng(10), 64, 64), "jpg")
    data = good.read_bytes()
    junk = tmp_path / "b.jpg"
    junk.write_bytes(data[:-2] + b"\x00\x01\x02" + data[-2:])
    assert np.array_equal(read_frame(junk), read_frame(good))
    assert "extraneous bytes before marker 0xd9" in capfd.readouterr().err  # passed on
