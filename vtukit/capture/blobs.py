"""Blobs (thesis 4.2.4): connected components of the threshold mask, filtered and centred.

`detect_blobs` labels 8-connected components (cv2.connectedComponents, the algorithm the thesis
wrote by hand), drops those outside [min_area, max_area], applies the thesis's
double-detection rule (of two blobs closer than min_distance only the larger is kept) and gives
sub-pixel centroids. With `gray_or_weights` the centroid is weighted by it over the component
grown by one pixel, so edge pixels the morphological open removed still count. `process_frame`
weights with the HSV mask before the open: measured on the demo study that is closer to the
simulator's visible-region centroids than the opened mask's own centroid (front 0.11 vs 0.13 px,
side views 0.17 vs 0.20 px RMSE) and closer than a soft saturation membership (0.15 / 0.21 px).
`process_frame` computes that case without growing the whole label image, from
cv2.connectedComponentsWithStats' areas, boxes and (exact) coordinate sums, and opens and labels
only the box of the thresholded pixels (grown by the open's reach), where the threshold ran on
the whole region of interest.

`FrameChain` runs the whole per-frame chain over a take and keeps the region of interest: the
box around the previous frame's blobs plus a margin (first a tighter one, from how fast the
blobs' extent moves); the full frame on the first frame, whenever fewer blobs are found than in
the frame before, or when a blob touches the box's edge. After the pixels, the per-blob work
runs on Python lists (`_listed_blobs`): a frame has a few dozen labels, for which numpy's cost
per call was most of the chain's time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import cv2
import numpy as np

from vtukit.capture.threshold import (
    OPEN_KERNEL,
    HsvRange,
    Roi,
    Undistorter,
    clip_roi,
    hsv_patch_mask,
)
from vtukit.core.config import section_defaults

DEFAULTS = section_defaults("blobs")


@dataclass(frozen=True)
class BlobParams:
    """config `blobs` (defaults: schemas/config.schema.yaml)."""

    min_area: float = DEFAULTS["min_area"]  # px
    max_area: float = DEFAULTS["max_area"]
    min_distance: float = DEFAULTS["min_distance"]  # px between centroids (double-detection rule)
    open_px: int = DEFAULTS["open_px"]  # 3x3 morphological open iterations
    roi_margin: int = DEFAULTS["roi_margin"]  # px around the previous frame's blobs

    @classmethod
    def from_config(cls, config: dict, width: int | None = None) -> BlobParams:
        """From config["blobs"] (keys as the fields), defaults for what is not given; with the
        frame `width`, the pixel keys scaled for it (pixel_factor)."""
        given = dict(config.get("blobs") or {})
        given.pop("reference_width", None)
        unknown = set(given) - set(cls.__dataclass_fields__)
        if unknown:
            raise ValueError(f"config blobs: unknown keys {sorted(unknown)}")
        params = cls(**given)
        return params if width is None else params.scaled(pixel_factor(config, width))

    def scaled(self, factor: float) -> BlobParams:
        """Lengths times `factor`, areas times its square (the morphological open is kept)."""
        if factor == 1.0:
            return self
        return replace(
            self,
            min_area=self.min_area * factor**2,
            max_area=self.max_area * factor**2,
            min_distance=self.min_distance * factor,
            roi_margin=int(round(self.roi_margin * factor)),
        )


def pixel_factor(config: dict, width: int) -> float:
    """How much larger than the config's pixel keys a frame `width` px wide needs them: width /
    blobs.reference_width, never below 1 (0 = never scale)."""
    reference = (config.get("blobs") or {}).get("reference_width", DEFAULTS["reference_width"])
    return max(1.0, width / reference) if reference else 1.0


@dataclass
class Blobs:
    centroids: np.ndarray  # (m, 2) float64, raw (distorted) image pixels
    areas: np.ndarray  # (m,) pixels of the component
    bboxes: np.ndarray  # (m, 4) int x, y, width, height
    undistorted: np.ndarray  # (m, 2) centroids in the undistorted image (new matrix K)
    roi: Roi | None = None  # where the chain looked
    # the opened mask where it can be non-zero, its top-left corner (x, y) and the frame's
    # (height, width): `mask` makes the full-size mask from them only when it is asked for
    patch: tuple[np.ndarray, tuple[int, int], tuple[int, int]] | None = field(
        default=None, repr=False
    )
    _mask: np.ndarray | None = field(default=None, init=False, repr=False)

    def __len__(self) -> int:
        return len(self.centroids)

    @property
    def mask(self) -> np.ndarray | None:
        """The frame's threshold mask (0/255, the frame's size, zeros outside the roi)."""
        if self._mask is None and self.patch is not None:
            opened, (x, y), shape = self.patch
            self._mask = np.zeros(shape, np.uint8)
            self._mask[y : y + opened.shape[0], x : x + opened.shape[1]] = opened
        return self._mask

    @classmethod
    def empty(cls) -> Blobs:
        return cls(np.empty((0, 2)), np.empty(0), np.empty((0, 4), np.int64), np.empty((0, 2)))


def detect_blobs(
    mask: np.ndarray,
    min_area: float,
    max_area: float,
    min_distance: float,
    gray_or_weights: np.ndarray | None = None,
    origin: tuple[int, int] = (0, 0),
) -> Blobs:
    """Blobs of a 0/255 mask, ordered by centroid row then column; `origin` (x, y) is added to
    the coordinates (a cropped mask). `undistorted` is left equal to `centroids`."""
    ltype = cv2.CV_16U if mask.size < 9 * 65535 else cv2.CV_32S
    count, labels = cv2.connectedComponents(mask, connectivity=8, ltype=ltype)
    if count <= 1:
        return Blobs.empty()
    # stats from the foreground pixels only (connectedComponentsWithStats scans every pixel)
    xy, owner = _foreground(mask, labels)
    areas = np.bincount(owner, minlength=count).astype(np.float64)
    centres = _centroids(xy, owner, None, count)
    if gray_or_weights is not None:
        grown = _grow_labels(labels)
        wxy, wowner = _foreground(gray_or_weights, grown)
        values = gray_or_weights[wxy[:, 1], wxy[:, 0]].astype(np.float64)
        weighted = _centroids(wxy, wowner, values, count)
        centres = np.where(np.isfinite(weighted), weighted, centres)
    return _kept_blobs(centres, areas, _bboxes(xy, owner, count), (min_area, max_area),
                       min_distance, origin)  # fmt: skip


def _opened_blobs(raw: np.ndarray, params: BlobParams, origin: tuple[int, int], reference=None):
    """detect_blobs(open of `raw`, ..., gray_or_weights=raw) bit for bit, faster: the open and
    labelling are done only on the box of raw's pixels grown by the open's reach (outside it
    both masks are zero, and inside it the open sees the same pixels). Returns the blobs,
    Blobs.patch's opened part and corner, and the blobs' extent (_extent; None without blobs).
    `reference`: see _listed_blobs."""
    bx, by, bw, bh = cv2.boundingRect(raw)
    reach = params.open_px
    height, width = raw.shape
    x0, y0 = max(bx - reach, 0), max(by - reach, 0)
    x1, y1 = min(bx + bw + reach, width), min(by + bh + reach, height)
    crop = raw[y0:y1, x0:x1] if bw else raw[:0, :0]
    corner = (origin[0] + x0, origin[1] + y0)
    if not bw:
        return Blobs.empty(), crop, corner, None
    opened = cv2.morphologyEx(crop, cv2.MORPH_OPEN, OPEN_KERNEL, iterations=reach)
    framed = x0 > 0 and y0 > 0 and x1 < width and y1 < height
    blobs, extent = _listed_blobs(opened, crop, (x0, y0), framed, params, origin, reference)
    return blobs, opened, corner, extent


def _listed_blobs(opened, raw, offset, framed, params: BlobParams, origin, reference=None):
    """detect_blobs(opened, ..., gray_or_weights=raw) bit for bit, and the blobs' extent. The
    open never adds a pixel and a grown label equals the label on its own blob's pixels, so the
    weighted pixels are the blob's own plus the few raw pixels the open removed around it
    (_ring_rows), and equal weights give the plain mean's quotient. Worked out on Python lists:
    a frame has a few dozen labels, for which numpy's cost per call (most of the chain's time
    once the pixels are done) outweighs the arithmetic. The sums are whole numbers below 2**53
    (exact in any order); one division per centroid. A centroid is the sum over the region's
    origin divided, plus the origin, so it depends on the origin in its last bit: `reference`
    (x, y) gives it as if the region had started there (the same bits as a search of that
    region)."""
    ltype = cv2.CV_16U if opened.size < 9 * 65535 else cv2.CV_32S
    count, labels, stats, centroids = cv2.connectedComponentsWithStats(
        opened, connectivity=8, ltype=ltype
    )
    stats_rows = stats.tolist()
    low, high = params.min_area, params.max_area
    kept = [i for i in range(1, count) if low <= stats_rows[i][4] <= high]
    if not kept:
        return Blobs.empty(), None
    ring_rows = _ring_rows(raw, opened, labels, count, framed)
    means = centroids.tolist()
    ox, oy = offset
    gx, gy = origin
    rx0, ry0 = (0, 0) if reference is None else (gx - reference[0], gy - reference[1])
    blobs = []  # (y, x, area, box) per kept label
    for i in kept:
        bx, by, bw, bh, pixels = stats_rows[i]
        area = float(pixels)
        sx = round(means[i][0] * area) + area * (ox + rx0)  # OpenCV's mean times its area
        sy = round(means[i][1] * area) + area * (oy + ry0)
        if ring_rows is not None:
            n, rx, ry = ring_rows[i]
            sx, sy, area_w = sx + (rx + n * (ox + rx0)), sy + (ry + n * (oy + ry0)), area + n
        else:
            area_w = area
        blobs.append((sy / area_w, sx / area_w, area, (bx + ox + rx0, by + oy + ry0, bw, bh)))
    blobs.sort(key=lambda b: (b[0], b[1]))  # by position, as _kept_blobs (stable: ties by label)
    blobs = _listed_singles(blobs, params.min_distance)
    if reference is not None:
        gx, gy = reference
    points = np.array([(x + gx, y + gy) for y, x, _, _ in blobs], dtype=np.float64)
    boxes = [(x + gx, y + gy, w, h) for _, _, _, (x, y, w, h) in blobs]
    extent = (
        min(b[0] for b in boxes),
        min(b[1] for b in boxes),
        max(b[0] + b[2] for b in boxes),
        max(b[1] + b[3] for b in boxes),
    )
    areas = np.array([b[2] for b in blobs], dtype=np.float64)
    found = Blobs(points, areas, np.array(boxes, dtype=np.int64), points.copy())
    return found, extent


def _listed_singles(blobs: list, min_distance: float) -> list:
    """_drop_doubles on (y, x, area, box) sorted by y, x: the same pairs count as close (a pair
    whose y differ by min_distance or more cannot be, sqrt(dx*dx + dy*dy) >= |dy| in floating
    point too), the larger first, of equal areas the first by position."""
    if len(blobs) < 2 or min_distance <= 0:
        return blobs
    close: dict[int, list[int]] = {}
    for i, (yi, xi, _, _) in enumerate(blobs):
        for j in range(i + 1, len(blobs)):
            yj, xj = blobs[j][0], blobs[j][1]
            if yj - yi >= min_distance:
                break
            dx, dy = xi - xj, yi - yj
            if math.sqrt(dx * dx + dy * dy) < min_distance:
                close.setdefault(i, []).append(j)
                close.setdefault(j, []).append(i)
    if not close:
        return blobs
    alive = [True] * len(blobs)
    for i in sorted(range(len(blobs)), key=lambda t: -blobs[t][2]):
        if alive[i]:
            for j in close.get(i, ()):
                alive[j] = False
    return [b for b, keep in zip(blobs, alive, strict=True) if keep]


_DX = np.array([[-1, 0, 1, -1, 0, 1, -1, 0, 1]], np.int32)  # the 3x3 neighbourhood
_DY = np.array([[-1, -1, -1, 0, 0, 0, 1, 1, 1]], np.int32)


def _ring_sums(raw: np.ndarray, opened: np.ndarray, labels: np.ndarray, count: int, clip=True):
    """(count, 3) pixels, sum of x, sum of y per grown label (_grow_labels: the largest label
    of the 3x3 neighbourhood) of the raw mask's pixels the open removed, without growing the
    whole image; None when the open removed nothing. Row 0 gathers those touching no blob.
    clip=False: no such pixel lies on the image's border."""
    found = cv2.findNonZero(cv2.subtract(raw, opened))
    if found is None:
        return None
    xy = found.reshape(-1, 2)
    x, y = xy[:, :1] + _DX, xy[:, 1:] + _DY
    if clip:  # outside the image: the pixel's own neighbours
        height, width = labels.shape[:2]
        x, y = np.clip(x, 0, width - 1), np.clip(y, 0, height - 1)
    owner = labels[y, x].max(axis=1)
    sums = np.empty((count, 3))
    sums[:, 0] = np.bincount(owner, minlength=count)
    sums[:, 1] = np.bincount(owner, xy[:, 0], minlength=count)
    sums[:, 2] = np.bincount(owner, xy[:, 1], minlength=count)
    return sums


def _ring_rows(raw: np.ndarray, opened: np.ndarray, labels: np.ndarray, count: int, framed: bool):
    """_ring_sums as a list of rows; 16-bit labels grown with one dilation (its border ignores
    the outside, as the clipped neighbourhood repeats pixels inside): fewer numpy calls."""
    if labels.dtype != np.uint16:
        ring = _ring_sums(raw, opened, labels, count, clip=not framed)
        return None if ring is None else ring.tolist()
    found = cv2.findNonZero(cv2.subtract(raw, opened))
    if found is None:
        return None
    x, y = found[:, 0, 0], found[:, 0, 1]
    owner = cv2.dilate(labels, OPEN_KERNEL)[y, x]
    pixels = np.bincount(owner, minlength=count).tolist()
    sum_x = np.bincount(owner, x, minlength=count).tolist()
    sum_y = np.bincount(owner, y, minlength=count).tolist()
    return list(zip(pixels, sum_x, sum_y, strict=True))


def _kept_blobs(centres, areas, bboxes, area_range, min_distance, origin) -> Blobs:
    """The blobs within the area range that the double-detection rule keeps, by position."""
    labelled = areas[1:]  # label 0 is the background
    keep = np.flatnonzero((labelled >= area_range[0]) & (labelled <= area_range[1])) + 1
    # label numbers depend on the crop and OpenCV's threads (block-based labelling in
    # stripes), so the blobs go by position, also into the double-detection rule
    keep = keep[np.lexsort((centres[keep, 0], centres[keep, 1]))]
    keep = _drop_doubles(centres[keep], areas[keep], min_distance, keep)
    bboxes = bboxes[keep]
    bboxes[:, :2] += np.array(origin, dtype=np.int64)
    points = centres[keep] + np.array(origin, dtype=np.float64)
    return Blobs(points, areas[keep], bboxes, points.copy())


# float32 holds every integer below 2**24 exactly; an 8-connected labelling has at most one
# label per 4 pixels, so this covers frames up to 64 Mpx (16x 4K).
FLOAT_EXACT_LABELS = 2**24


def _grow_labels(labels: np.ndarray) -> np.ndarray:
    """The labels dilated by one 3x3 step (the larger label wins where two meet).

    OpenCV's morphology takes 8/16-bit and float images but not CV_32S, which
    connectedComponents returns for frames of 720p and more: those are dilated as float32
    (exact, see FLOAT_EXACT_LABELS) and brought back to int32. 16-bit labels are dilated as
    they are, so smaller frames give the same centroids as before."""
    if labels.dtype == np.uint16:
        return cv2.dilate(labels, OPEN_KERNEL)
    if int(labels.max()) >= FLOAT_EXACT_LABELS:
        raise ValueError(f"{int(labels.max())} blobs in one mask: too many to label")
    return cv2.dilate(labels.astype(np.float32), OPEN_KERNEL).astype(np.int32)


def _foreground(image: np.ndarray, labels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(N, 2) x, y (int32) of the non-zero pixels of `image` that carry a label, and their
    labels."""
    nonzero = image if image.dtype == np.uint8 else cv2.compare(image, 0.0, cv2.CMP_GT)
    found = cv2.findNonZero(nonzero)
    if found is None:
        return np.empty((0, 2), np.int32), np.empty(0, np.int64)
    xy = found.reshape(-1, 2)
    owner = labels[xy[:, 1], xy[:, 0]]
    inside = owner > 0
    if inside.all():  # a mask and its own labels
        return xy, owner
    return xy[inside], owner[inside]


def _centroids(xy: np.ndarray, owner: np.ndarray, weights: np.ndarray | None, count: int):
    total = np.bincount(owner, weights, minlength=count)
    sx = np.bincount(owner, xy[:, 0] if weights is None else xy[:, 0] * weights, minlength=count)
    sy = np.bincount(owner, xy[:, 1] if weights is None else xy[:, 1] * weights, minlength=count)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.column_stack([sx / total, sy / total])


def _bboxes(xy: np.ndarray, owner: np.ndarray, count: int) -> np.ndarray:
    """(count, 4) x, y, width, height per label (zeros for labels without pixels)."""
    boxes = np.zeros((count, 4), np.int64)
    # a stable sort of 16-bit keys is a radix sort
    keys = owner.astype(np.uint16) if count <= 65536 else owner
    order = np.argsort(keys, kind="stable")
    pixels = np.bincount(owner, minlength=count)
    labels = np.flatnonzero(pixels)
    starts = (np.cumsum(pixels) - pixels)[labels]
    x, y = xy[order, 0].astype(np.int64), xy[order, 1].astype(np.int64)
    x0, x1 = np.minimum.reduceat(x, starts), np.maximum.reduceat(x, starts)
    y0, y1 = np.minimum.reduceat(y, starts), np.maximum.reduceat(y, starts)
    boxes[labels] = np.column_stack([x0, y0, x1 - x0 + 1, y1 - y0 + 1])
    return boxes


def _drop_doubles(
    points: np.ndarray, areas: np.ndarray, min_distance: float, labels: np.ndarray
) -> np.ndarray:
    """Labels kept by the double-detection rule, in the order given: larger blobs first (of
    equal areas, the one given first)."""
    if len(points) < 2 or min_distance <= 0:
        return labels
    gaps = points[:, None] - points[None]
    close = np.sqrt((gaps * gaps).sum(axis=2)) < min_distance  # np.linalg.norm's arithmetic
    np.fill_diagonal(close, False)
    if not close.any():
        return labels
    alive = np.ones(len(points), bool)
    for i in np.argsort(-areas, kind="stable"):
        if alive[i]:
            alive[close[i]] = False  # the smaller neighbours of a kept blob go
    return labels[alive]


def process_frame(
    bgr: np.ndarray,
    hsv: HsvRange,
    undistorter: Undistorter | None,
    params: BlobParams,
    roi: Roi | None = None,
) -> Blobs:
    """The per-frame chain on the raw image: threshold (inside `roi`), blobs, undistorted
    centroids. The returned Blobs gives the full-size mask (zeros outside the roi)."""
    return _frame_blobs(bgr, hsv, undistorter, params, roi)[0]


def _frame_blobs(bgr, hsv: HsvRange, undistorter, params: BlobParams, roi: Roi | None, wider=None):
    """process_frame's blobs and their extent (_extent; None without blobs); `wider`: a region
    holding `roi` whose search the centroids' bits are to match (_listed_blobs)."""
    h, w = bgr.shape[:2]
    x0, y0, x1, y1 = clip_roi(roi, w, h)
    raw = hsv_patch_mask(bgr[y0:y1, x0:x1], hsv)
    if params.open_px > 0:
        reference = None if wider is None else clip_roi(wider, w, h)[:2]
        blobs, opened, corner, extent = _opened_blobs(raw, params, (x0, y0), reference)
    else:
        blobs = detect_blobs(
            raw, params.min_area, params.max_area, params.min_distance, origin=(x0, y0)
        )
        opened, corner = raw, (x0, y0)
        extent = _extent(blobs) if len(blobs) else None
    if undistorter is not None and len(blobs):
        blobs.undistorted = undistorter.points(blobs.centroids)
    blobs.roi, blobs.patch = (x0, y0, x1, y1), (opened, corner, (h, w))
    return blobs, extent


def _extent(blobs: Blobs) -> Roi:
    """x0, y0, x1, y1 (exclusive) of the blobs' boxes together."""
    b = blobs.bboxes
    x0, y0 = b[:, :2].min(axis=0).tolist()
    x1, y1 = (b[:, :2] + b[:, 2:]).max(axis=0).tolist()
    return x0, y0, x1, y1


def _grown(extent: Roi, margin: int, width: int, height: int) -> Roi:
    x0, y0, x1, y1 = extent
    return clip_roi((x0 - margin, y0 - margin, x1 + margin, y1 + margin), width, height)


def _touches_edge(extent: Roi, roi: Roi, width: int, height: int) -> bool:
    """Whether a blob of the boxes' `extent` reaches the roi's edge (not the frame's)."""
    x0, y0, x1, y1 = roi
    left = extent[0] <= x0 and x0 > 0
    top = extent[1] <= y0 and y0 > 0
    right = extent[2] >= x1 and x1 < width
    bottom = extent[3] >= y1 and y1 < height
    return left or top or right or bottom


class FrameChain:
    """process_frame over a take's frames, with the region of interest carried along.

    The blobs are first looked for in a tighter window, the previous blobs' extent grown by
    twice how far its edges last moved outwards plus a quarter of roi_margin (never more than
    roi_margin): at the markers' speed that holds them all and spares a third to a half of
    the pixels to threshold (demo, 640x480: front 58 000 instead of 83 000, side 22 000
    instead of 40 000). When it finds fewer blobs than the frame before or one touches its edge, the
    roi_margin window is searched as before, then the whole frame. The blobs are those of the
    roi_margin window, bit for bit, unless one appears wholly between the two windows while
    none is lost, or thresholded pixels between them (speckle) widen that window's crop and a
    pixel the open removed touches two blobs (it goes to the larger label, whose number
    follows the crop: a tie between two touching markers decided the other way)."""

    def __init__(self, hsv: HsvRange, undistorter: Undistorter | None, params: BlobParams):
        self.hsv, self.undistorter, self.params = hsv, undistorter, params
        self._roi: Roi | None = None
        self._near: Roi | None = None  # the tighter window (None: as wide as _roi)
        self._extent: Roi | None = None  # the previous frame's blobs'
        self._last_count = 0
        self.full_frames = 0  # how often the chain looked at the whole frame

    def __call__(self, bgr: np.ndarray) -> Blobs:
        h, w = bgr.shape[:2]
        blobs = extent = None
        for roi in (self._near, self._roi):
            if roi is None:
                continue
            blobs, extent = _frame_blobs(
                bgr, self.hsv, self.undistorter, self.params, roi, self._roi
            )
            if len(blobs) < self._last_count or (
                extent is not None and _touches_edge(extent, roi, w, h)
            ):
                blobs = None
            else:
                break
        if blobs is None:
            blobs, extent = _frame_blobs(bgr, self.hsv, self.undistorter, self.params, None)
            self.full_frames += 1
        self._last_count = len(blobs)
        self._next_windows(extent, w, h)
        return blobs

    def _next_windows(self, extent: Roi | None, width: int, height: int) -> None:
        margin = self.params.roi_margin
        self._roi = None if extent is None else _grown(extent, margin, width, height)
        near = None
        if extent is not None and self._extent is not None:
            (x0, y0, x1, y1), (p0, q0, p1, q1) = extent, self._extent
            moved = max(p0 - x0, q0 - y0, x1 - p1, y1 - q1, 0)
            tight = 2 * moved + margin // 4
            if tight < margin:
                near = _grown(extent, tight, width, height)
        self._near, self._extent = near, extent

    def lost(self) -> None:
        """Forget the region of interest (after an unreadable frame): search the next one whole."""
        self._roi = self._near = self._extent = None
        self._last_count = 0
