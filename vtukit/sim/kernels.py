"""Compiled (numba) loops of the renderer: the face's shading planes and per-pixel shading, the
raster's vertex projection, marker ray casting and compositing, sensor noise; each one pass
instead of a chain of numpy passes (render.py keeps the numpy / OpenCV versions as the
reference, render.KERNELS = False; tests/test_render.py checks that the two agree).

Compiled with cache=True: the machine code is kept in __pycache__ beside this file (or numba's
user cache dir when that is read-only), so a job loads it instead of compiling (~0.2 s instead of
several seconds). numba writes each cache file to a unique temporary file and renames it into
place, so parallel jobs racing to fill the cache are safe; the worst case is that each compiles.
No fastmath: the float32 arithmetic rounds as numpy's does, so most pixels agree bit for bit.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_F0, _F1 = np.float32(0.0), np.float32(1.0)


@njit(cache=True, nogil=True)
def _smoothstep(x: float) -> float:
    x = min(max(x, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


@njit(cache=True, nogil=True)
def _segment(x: float, xs) -> int:  # noqa: ANN001
    """j with xs[j] <= x < xs[j + 1] (xs increasing, x inside [xs[0], xs[-1])): a guess from
    the (nearly) even spacing, then corrected."""
    j = int((x - xs[0]) / (xs[1] - xs[0]))
    j = min(max(j, 0), len(xs) - 2)
    while j > 0 and xs[j] > x:
        j -= 1
    while j < len(xs) - 2 and xs[j + 1] <= x:
        j += 1
    return j


@njit(cache=True, nogil=True)
def _interp(x: float, xs, fs, j: int) -> float:  # noqa: ANN001
    """np.interp(x, xs, fs) given j = _segment(x, xs), with numpy's own arithmetic."""
    if x < xs[0]:
        return fs[0]
    if x >= xs[-1]:
        return fs[-1]
    if xs[j] == x:
        return fs[j]
    slope = (fs[j + 1] - fs[j]) / (xs[j + 1] - xs[j])
    return slope * (x - xs[j]) + fs[j]


@njit(cache=True, nogil=True)
def shade_face(image, ids, box, planes, material, lip_table, colours):  # noqa: ANN001, ANN201
    """Face pixels of `box` (x, y, w, h) into image (H, W, 3) float32, in place.

    planes (P + 1, 3, 3) float32: per drawn polygon the image-affine (u, v, 1) coefficients of
    shade, neutral x and neutral y; material (P + 1,) uint8: 0 skin, 1 lips, 2 mouth; lip_table
    (4, k): x samples, mouth line, upper and lower colour edges; colours (3, 3) float32: skin,
    lip, mouth BGR. Pixels with id < 0 keep the background."""
    xs, line, upper, lower = lip_table[0], lip_table[1], lip_table[2], lip_table[3]
    x_first, x_last = xs[0], xs[-1]
    skin = (colours[0, 0], colours[0, 1], colours[0, 2])  # locals: image stores cannot alias
    lips = (colours[1, 0], colours[1, 1], colours[1, 2])
    mouth = (colours[2, 0], colours[2, 1], colours[2, 2])
    bx, by, bw, bh = box
    for row in range(by, by + bh):
        v = np.float32(row)
        for col in range(bx, bx + bw):
            k = ids[row, col]
            if k < 0:
                continue
            u = np.float32(col)
            shade = u * planes[k, 0, 0] + v * planes[k, 1, 0] + planes[k, 2, 0]
            kind = material[k]
            if kind == 1:
                x0 = u * planes[k, 0, 1] + v * planes[k, 1, 1] + planes[k, 2, 1]
                y0 = u * planes[k, 0, 2] + v * planes[k, 1, 2] + planes[k, 2, 2]
                xd, yd = np.float64(x0), np.float64(y0)
                j = _segment(xd, xs)
                if yd >= _interp(xd, xs, line, j):
                    edge = _interp(xd, xs, upper, j) - yd
                else:
                    edge = yd - _interp(xd, xs, lower, j)
                inside_x = min(xd - x_first, x_last - xd)
                lip = np.float32(_smoothstep(0.5 + edge / 0.5) * _smoothstep(0.5 + inside_x / 0.5))
                for c in range(3):
                    image[row, col, c] = (skin[c] * (_F1 - lip) + lips[c] * lip) * shade
            else:
                tint = mouth if kind == 2 else skin
                for c in range(3):
                    image[row, col, c] = shade * tint[c]


@njit(cache=True, nogil=True)
def add_noise(image, uniform, table):  # noqa: ANN001, ANN201
    """image += table[uniform], clipped to [0, 1], in place (flat float32 / uint16 arrays)."""
    for k in range(image.size):
        value = image[k] + table[uniform[k]]
        image[k] = min(max(value, _F0), _F1)


@njit(cache=True, nogil=True)
def _dome_hit(x: float, y: float, a: float, domes, i: int) -> float:  # noqa: ANN001
    """Ray parameter (camera z) of the ray (x, y, 1)'s first hit on dome i's outer half, or inf."""
    b = x * domes[0, i] + y * domes[1, i] + domes[2, i]
    disc = b * b - a * domes[6, i]
    if not disc > 0:
        return np.inf
    t = (b - np.sqrt(disc)) / a
    above = (x * t - domes[0, i]) * domes[3, i] + (y * t - domes[1, i]) * domes[4, i]
    if above + (t - domes[2, i]) * domes[5, i] >= 0.0:
        return t
    return np.inf


@njit(cache=True, nogil=True)
def _face_depth(x: float, y: float, planes, k: int) -> float:  # noqa: ANN001
    """Camera z where the ray meets face patch k's plane inside the patch's box, or inf."""
    denom = planes[0, k] * x + planes[1, k] * y + planes[2, k]
    if not abs(denom) > 1e-12:
        return np.inf
    t = planes[3, k] / denom
    px, py = x * t, y * t
    inside = px >= planes[4, k] and py >= planes[5, k] and t >= planes[6, k]
    inside = inside and px <= planes[7, k] and py <= planes[8, k] and t <= planes[9, k]
    return t if inside and t > 0 else np.inf


@njit(cache=True, nogil=True)
def _in_front(x: float, y: float, a: float, t: float, domes, i: int, pair_ptr, pair_j) -> bool:  # noqa: ANN001, E501
    """No neighbour's dome is hit nearer than t (marker i's hit) along the ray."""
    for q in range(pair_ptr[i], pair_ptr[i + 1]):
        if not t <= _dome_hit(x, y, a, domes, pair_j[q]):
            return False
    return True


@njit(cache=True, nogil=True)
def cast_markers(
    grid, windows, ss, domes, reach, pair_ptr, pair_j, cell_compact, planes, margin, out
):  # noqa: ANN001, ANN201, E501
    """Ray cast every sub-pixel sample of every marker window in one sub-frame.

    grid (H + 2, W + 2, 2): ideal normalised coordinates of the pixel centres from -1; windows
    (m, 6) int64: owner, u0, u1, v0, v1, first cell; domes (7, n) (render._MarkerCaster._domes);
    reach (3, n): the pixel circle (u, v, radius) holding each dome's image (pixels wholly
    outside it are skipped: their samples cannot hit);
    the neighbours j of marker i are pair_j[pair_ptr[i]:pair_ptr[i + 1]]; cell_compact: each
    cell's face patch (column of planes, -1 none). A sample counts for its owner when its hit is
    no farther than the face (+ margin) and than every neighbour's dome. Accumulates into out:
    rows 0-3 per cell (samples, sum of hit x, y, z), then rows 4-6 of the first n columns per
    marker (samples, sum of sample u, v)."""
    # a sample sits at pixel + offset; in the grid (index = pixel + 1) its left / upper
    # neighbour is pixel + step and its weight the same for every pixel
    offsets = (np.arange(ss) + 0.5) / ss - 0.5
    step = np.floor(offsets + 1.0).astype(np.int64)
    frac = offsets + 1.0 - step
    for b in range(windows.shape[0]):
        i, u0, u1 = windows[b, 0], windows[b, 1], windows[b, 2]
        v0, v1, first = windows[b, 3], windows[b, 4], windows[b, 5]
        width = u1 - u0
        cu, cv, radius = reach[0, i], reach[1, i], reach[2, i] + 0.7072  # + half a diagonal
        # running sums in registers, added in the same order as into memory (same rounding)
        seen, sum_u, sum_v = out[4, i], out[5, i], out[6, i]
        for row in range(v1 - v0):
            for kv in range(ss):
                r0, fv = v0 + row + step[kv], frac[kv]
                v = v0 + row + offsets[kv]
                for col in range(width):
                    du, dv = u0 + col - cu, v0 + row - cv
                    if du * du + dv * dv > radius * radius:
                        continue
                    cell = first + row * width + col
                    k = cell_compact[cell]
                    n, px, py, pz = out[0, cell], out[1, cell], out[2, cell], out[3, cell]
                    for ku in range(ss):
                        c0, fu = u0 + col + step[ku], frac[ku]
                        x = (grid[r0, c0, 0] * (1 - fu) + grid[r0, c0 + 1, 0] * fu) * (1 - fv) + (
                            grid[r0 + 1, c0, 0] * (1 - fu) + grid[r0 + 1, c0 + 1, 0] * fu
                        ) * fv
                        y = (grid[r0, c0, 1] * (1 - fu) + grid[r0, c0 + 1, 1] * fu) * (1 - fv) + (
                            grid[r0 + 1, c0, 1] * (1 - fu) + grid[r0 + 1, c0 + 1, 1] * fu
                        ) * fv
                        a = x * x + y * y + 1.0
                        t = _dome_hit(x, y, a, domes, i)
                        if t == np.inf or not _in_front(x, y, a, t, domes, i, pair_ptr, pair_j):
                            continue
                        if k >= 0 and not t <= _face_depth(x, y, planes, k) + margin:
                            continue
                        n += 1.0
                        px += x * t
                        py += y * t
                        pz += t
                        seen += 1.0
                        sum_u += u0 + col + offsets[ku]
                        sum_v += v
                    out[0, cell], out[1, cell], out[2, cell], out[3, cell] = n, px, py, pz
        out[4, i], out[5, i], out[6, i] = seen, sum_u, sum_v


@njit(cache=True, nogil=True)
def _plane_into(uv, tri, values, out, p: int) -> None:  # noqa: ANN001
    """render._plane_coefficients of one triangle, float64 rounded to float32, into out[p]."""
    a, b, c = tri[0], tri[1], tri[2]
    e1u, e1v = uv[b, 0] - uv[a, 0], uv[b, 1] - uv[a, 1]
    e2u, e2v = uv[c, 0] - uv[a, 0], uv[c, 1] - uv[a, 1]
    det = e1u * e2v - e1v * e2u
    inv = 1.0 / det if abs(det) > 1e-9 else 0.0
    for k in range(values.shape[1]):
        d1, d2 = values[b, k] - values[a, k], values[c, k] - values[a, k]
        cu = (d1 * e2v - d2 * e1v) * inv
        cv = (d2 * e1u - d1 * e2u) * inv
        out[p, 0, k] = np.float32(cu)
        out[p, 1, k] = np.float32(cv)
        out[p, 2, k] = np.float32(values[a, k] - cu * uv[a, 0] - cv * uv[a, 1])


@njit(cache=True, nogil=True)
def patch_planes(uv, triangles, first, second, values, out):  # noqa: ANN001, ANN201
    """render.FaceScene._patch_planes: per drawn patch p the mean of the image-affine planes of
    triangles first[p] and second[p] (float32, as numpy rounds them); out has a zero row last."""
    scratch = np.empty((2, 3, values.shape[1]), np.float32)
    half = np.float32(0.5)
    for p in range(len(first)):
        _plane_into(uv, triangles[first[p]], values, scratch, 0)
        _plane_into(uv, triangles[second[p]], values, scratch, 1)
        for r in range(3):
            for k in range(values.shape[1]):
                out[p, r, k] = half * (scratch[0, r, k] + scratch[1, r, k])
    out[len(first)] = 0.0


@njit(cache=True, nogil=True)
def project_camera(points, fx, fy, cx, cy, dist):  # noqa: ANN001, ANN201
    """(n, 3) camera-frame points -> (n, 2) distorted pixels: the pinhole and the radial (k1, k2,
    k3) + tangential (p1, p2) lens model of cv2.projectPoints, without its Jacobians (which it
    always computes); agrees with it to ~1e-12 px."""
    k1, k2, p1, p2, k3 = dist[0], dist[1], dist[2], dist[3], dist[4]
    out = np.empty((points.shape[0], 2))
    for n in range(points.shape[0]):
        z = points[n, 2]
        inv = 1.0 / z if z != 0.0 else 1.0
        x, y = points[n, 0] * inv, points[n, 1] * inv
        r2 = x * x + y * y
        radial = 1.0 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2
        xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
        yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
        out[n, 0] = xd * fx + cx
        out[n, 1] = yd * fy + cy
    return out


@njit(cache=True, nogil=True)
def composite(image, windows, coverage, colour, region):  # noqa: ANN001, ANN201
    """render._MarkerCaster.composite: the domes' per-cell coverage (n_cells,) and colour
    (n_cells, 3) summed over the windows (rows as in cast_markers) in float32, then mixed into
    image (H, W, 3) float32 over region (u0, u1, v0, v1), in place, rounding as numpy does."""
    ru0, ru1, rv0, rv1 = region
    cover = np.zeros((rv1 - rv0, ru1 - ru0), np.float32)
    paint = np.zeros((rv1 - rv0, ru1 - ru0, 3), np.float32)
    for b in range(windows.shape[0]):
        u0, u1, v0, v1, first = (
            windows[b, 1],
            windows[b, 2],
            windows[b, 3],
            windows[b, 4],
            windows[b, 5],
        )
        for row in range(v1 - v0):
            for col in range(u1 - u0):
                cell = first + row * (u1 - u0) + col
                r, c = v0 - rv0 + row, u0 - ru0 + col
                cover[r, c] = np.float32(np.float64(cover[r, c]) + coverage[cell])
                for ch in range(3):
                    paint[r, c, ch] = np.float32(np.float64(paint[r, c, ch]) + colour[cell, ch])
    for r in range(rv1 - rv0):
        for c in range(ru1 - ru0):
            keep = _F1 - cover[r, c]
            for ch in range(3):
                image[rv0 + r, ru0 + c, ch] = image[rv0 + r, ru0 + c, ch] * keep + paint[r, c, ch]
