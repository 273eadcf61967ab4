# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Expected images computed from the geometry alone, independently of both renderers.

For a point field that is a linear function of position (s = g.x + c at every grid
point), trilinear interpolation reproduces that function exactly in every cell, however
curved, twisted, folded or collapsed the cell is. The rendering integral then depends only
on the region the grid covers, not on its cells, so it can be computed here from where
each ray is inside the grid: its crossings with the grid's boundary faces (bilinear
patches, intersected analytically), counted by their sense. The integral along those
segments is taken with a very small step (`samples` per segment). Fields that are not
linear (cell data, blanking, NaN) work too when field(points) can evaluate them exactly,
as on a rectilinear grid.
"""
import warnings

import numpy as np


def camera_frame(camera):
    """View direction d, up u and right r of a scene camera (scene-format.md)."""
    d = np.asarray(camera["focal_point"], float) - np.asarray(camera["position"], float)
    d /= np.linalg.norm(d)
    u = np.asarray(camera["view_up"], float)
    u = u - np.dot(u, d) * d
    u /= np.linalg.norm(u)
    return d, u, np.cross(d, u)


def camera_rays(camera, size):
    """Origins and unit directions of the pixel rays (scene-format.md), row 0 at the top."""
    width, height = size
    position = np.asarray(camera["position"], float)
    d, u, r = camera_frame(camera)
    x = 2.0 * (np.arange(width) + 0.5) / width - 1.0
    y = 1.0 - 2.0 * (np.arange(height) + 0.5) / height
    y, x = np.meshgrid(y, x, indexing="ij")
    x, y = x.ravel()[:, None], y.ravel()[:, None]
    aspect = width / height
    if camera.get("parallel_projection", False):
        s = camera["parallel_scale"]
        origins = position + x * s * aspect * r + y * s * u
        directions = np.broadcast_to(d, origins.shape).copy()
    else:
        tangent = np.tan(np.radians(camera["view_angle"]) / 2.0)
        directions = d + x * tangent * aspect * r + y * tangent * u
        directions /= np.linalg.norm(directions, axis=1, keepdims=True)
        origins = np.broadcast_to(position, directions.shape).copy()
    return origins, directions


def boundary_quads(points):
    """Corners (P00, P10, P11, P01) of the grid's six boundary faces, each shaped (F, 3),
    and for each face the sign that turns (P10 - P00) x (P01 - P00) outwards."""
    faces = [points[:, :, 0], points[:, :, -1], points[:, 0, :], points[:, -1, :],
             points[0], points[-1]]
    # d/d(first face axis) x d/d(second) is -e_i on face i (axes k, j), +e_j on face j
    # (axes k, i) and -e_k on face k (axes j, i) for a right-handed grid.
    senses = [1.0, -1.0, -1.0, 1.0, 1.0, -1.0]
    corners, outward = [[], [], [], []], []
    for face, sense in zip(faces, senses):
        for c, (a, b) in enumerate(((0, 0), (1, 0), (1, 1), (0, 1))):
            corner = face[a:face.shape[0] - 1 + a, b:face.shape[1] - 1 + b]
            corners[c].append(corner.reshape(-1, 3))
        outward.append(np.full((face.shape[0] - 1) * (face.shape[1] - 1), sense))
    return [np.concatenate(c) for c in corners], np.concatenate(outward) * _handedness(points)


def _handedness(points):
    """+1 for a grid whose (i, j, k) directions are right-handed, -1 otherwise (by the sum
    of the cell Jacobians, so that a few folded or collapsed cells do not decide it)."""
    di = points[1:, 1:, 1:] - points[1:, 1:, :-1]
    dj = points[1:, 1:, 1:] - points[1:, :-1, 1:]
    dk = points[1:, 1:, 1:] - points[:-1, 1:, 1:]
    return np.sign(np.sum(np.einsum("...k,...k", di, np.cross(dj, dk))))


def _patch_hits(origins, directions, quads):
    """Crossings of rays with bilinear patches, for pairs given as rows of origins,
    directions and quads: the ray parameter t (NaN where there is none) and the normal
    P_u x P_v there, two candidates per pair. P(u, v) = P00 + b u + c v + a u v = O + t D
    projected on two directions e1, e2 normal to D leaves a quadratic in u."""
    p00, p10, p11, p01 = quads
    a, b, c = p11 - p10 - p01 + p00, p10 - p00, p01 - p00
    size = np.maximum(np.linalg.norm(p11 - p00, axis=1), np.linalg.norm(p10 - p01, axis=1))
    tolerance = 1e-8 * (size + 1e-4 * np.linalg.norm(p00, axis=1))
    helper = np.where(np.abs(directions[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    e1 = np.cross(directions, helper)
    e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
    e2 = np.cross(directions, e1)
    (a1, b1, c1, d1), (a2, b2, c2, d2) = [
        [np.sum(q * e, axis=1) for q in (a, b, c, p00 - origins)] for e in (e1, e2)]
    qa = a1 * b2 - a2 * b1
    qb = a1 * d2 - a2 * d1 + b2 * c1 - b1 * c2
    qc = c1 * d2 - c2 * d1
    hits, normals, near_edges = [], [], []
    with np.errstate(divide="ignore", invalid="ignore"):
        discriminant = qb * qb - 4.0 * qa * qc
        linear = np.abs(qa) <= 1e-12 * (np.abs(qb) + np.abs(qc))
        q = -0.5 * (qb + np.copysign(np.sqrt(np.maximum(discriminant, 0.0)), qb))
        real = linear | (discriminant >= 0.0)
        for u in (np.where(linear, -qc / qb, q / qa), np.where(linear, np.nan, qc / q)):
            u = np.where(real, u, np.nan)
            den1, den2 = a1 * u + c1, a2 * u + c2
            v = np.where(np.abs(den1) >= np.abs(den2), -(b1 * u + d1) / den1,
                         -(b2 * u + d2) / den2)
            u1, v1 = u[:, None], v[:, None]
            point = p00 + a * (u1 * v1) + b * u1 + c * v1 - origins
            t = np.sum(point * directions, axis=1)
            # A degenerate patch (a collapsed edge) can give a root off the ray.
            on_ray = np.linalg.norm(point - t[:, None] * directions, axis=1) <= tolerance
            inside = (u >= 0.0) & (u <= 1.0) & (v >= 0.0) & (v <= 1.0) & on_ray
            hits.append(np.where(inside, t, np.nan))
            normals.append(np.cross(b + a * v1, c + a * u1) / size[:, None] ** 2)
            margin = np.minimum(np.minimum(u, 1.0 - u), np.minimum(v, 1.0 - v))
            near_edges.append(on_ray & (np.abs(margin) < 1e-6))
    return hits, normals, near_edges


def _candidate_pairs(origins, directions, quads, chunk=128):
    """(ray, face) pairs whose line passes through the face's bounding sphere. Faces are
    first culled per chunk of rays: a ray within A of the chunk's mean origin and B of its
    mean direction stays within A + B |t| of the mean ray."""
    corners = np.stack(quads)
    centre = corners.mean(axis=0)
    radius = np.sqrt(np.max(np.sum((corners - centre) ** 2, axis=2), axis=0))
    radius = radius * (1.0 + 1e-9) + 1e-300
    rays, faces = [], []
    for start in range(0, len(origins), chunk):
        o, d = origins[start:start + chunk], directions[start:start + chunk]
        o0, d0 = o.mean(axis=0), d.mean(axis=0)
        d0 /= np.linalg.norm(d0)
        spread_o = np.linalg.norm(o - o0, axis=1).max()
        spread_d = np.linalg.norm(d - d0, axis=1).max()
        w = centre - o0
        off_axis = np.linalg.norm(w - (w @ d0)[:, None] * d0, axis=1)
        reach = np.linalg.norm(w, axis=1) + radius
        near = np.nonzero(off_axis <= radius + spread_o + spread_d * reach)[0]
        w = centre[near][None] - o[:, None, :]
        along = np.einsum("nfk,nk->nf", w, d)
        distance2 = np.sum(w * w, axis=2) - along ** 2
        n, f = np.nonzero(distance2 <= radius[near][None] ** 2)
        rays.append(n + start)
        faces.append(near[f])
    return np.concatenate(rays), np.concatenate(faces)


def _rays_through_corners(origins, directions, quads, pairs):
    """Rays of the candidate pairs that pass within rounding of a corner of their patch
    (where the patch equations may degenerate to 0 / 0 and report no crossing)."""
    ray, face = pairs
    through = np.zeros(len(ray), bool)
    for corner in quads:
        w = corner[face] - origins[ray]
        off = w - np.sum(w * directions[ray], axis=1)[:, None] * directions[ray]
        scale = np.linalg.norm(corner[face], axis=1) + np.linalg.norm(w, axis=1)
        through |= np.linalg.norm(off, axis=1) <= 1e-12 * scale
    return ray[through]


def boundary_segments(origins, directions, points):
    """Segments (t >= 0) of each ray inside the grid, from the crossings of its boundary
    faces, shape (N, K, 2), NaN-padded; the mask of the rays for which they are reliable;
    and the mask of delicate rays (unreliable, or passing within rounding of an edge of
    a boundary face, where a ray may or may not meet the grid).

    Each crossing enters or leaves (by the outward normal). Crossings of the same sense at
    the same depth are one (a ray through an edge between two faces); coincident faces of
    opposite sense (a periodic seam) cancel. The ray is inside where more crossings
    entered than left before it. A ray is unreliable, and its segments NaN, when its count
    does not end at zero or when it meets a face at a grazing angle (a ray lying in a
    face's plane, such as a seam's)."""
    quads, outward = boundary_quads(points)
    tolerance = 1e-9 * np.ptp(points.reshape(-1, 3), axis=0).max()
    pairs = ray, face = _candidate_pairs(origins, directions, quads)
    t, normals, near = _patch_hits(origins[ray], directions[ray], [q[face] for q in quads])
    ray, face = np.concatenate([ray, ray]), np.concatenate([face, face])
    t, normals, near = np.concatenate(t), np.concatenate(normals), np.concatenate(near)
    found = ~np.isnan(t)
    # At a grazing angle, or at a collapsed corner of a patch (a pole), the sense of a
    # crossing is not to be trusted.
    with np.errstate(invalid="ignore"):
        facing = np.sum(normals * directions[ray], axis=1) * outward[face]
        steep = np.abs(facing) > 1e-6 * np.maximum(np.linalg.norm(normals, axis=1), 1e-3)
    grazing = found & ~steep
    grazed = np.unique(ray[grazing])
    through_corners = _rays_through_corners(origins, directions, quads, pairs)
    near_edges = np.unique(np.concatenate([ray[near], through_corners]))
    ray, t, sense = ray[found], t[found], np.where(facing[found] < 0.0, 1, -1)
    order = np.lexsort((t, ray))
    ray, t, sense = ray[order], t[order], sense[order]
    count = np.bincount(ray, minlength=len(origins))
    rank = np.arange(len(ray)) - np.repeat(np.cumsum(count) - count, count)
    width = max(2, int(count.max()))
    depths = np.full((len(origins), width), np.nan)
    senses = np.zeros((len(origins), width), int)
    depths[ray, rank], senses[ray, rank] = t, sense
    with np.errstate(invalid="ignore"):
        repeated = (np.diff(depths, axis=1) < tolerance) & (senses[:, 1:] == senses[:, :-1])
        senses[:, 1:][repeated] = 0
        level = np.cumsum(senses, axis=1)
        t0, t1 = np.maximum(depths[:, :-1], 0.0), depths[:, 1:]
        keep = (level[:, :-1] > 0) & (t1 > t0)
    segments = np.stack([np.where(keep, t0, np.nan), np.where(keep, t1, np.nan)], axis=-1)
    reliable = (level[:, -1] == 0) & (level >= 0).all(axis=1)
    reliable[grazed] = False
    segments[~reliable] = np.nan
    delicate = ~reliable
    delicate[near_edges] = True
    return segments[:, keep.any(axis=0)], reliable, delicate


def split_at_planes(origins, directions, segments, planes):
    """Cuts every segment where it crosses the planes x = planes[0][i], y = planes[1][j],
    z = planes[2][k], so that each piece lies in one cell of a rectilinear grid (where a
    cell-data or blanked field is smooth). Returns the pieces, (N, K', 2), NaN-padded."""
    cuts = [segments[..., 0], segments[..., 1]]
    with np.errstate(divide="ignore", invalid="ignore"):
        for axis, values in enumerate(planes):
            t = (np.asarray(values)[None, :] - origins[:, axis, None]) / directions[:, axis, None]
            cuts.append(np.where(np.isfinite(t), t, np.nan))
    cuts = np.sort(np.concatenate(cuts, axis=1), axis=1)
    t0, t1 = cuts[:, :-1], cuts[:, 1:]
    middle = 0.5 * (t0 + t1)
    with np.errstate(invalid="ignore"):
        inside = np.zeros(t0.shape, bool)
        for k in range(segments.shape[1]):
            inside |= (middle > segments[:, k:k + 1, 0]) & (middle < segments[:, k:k + 1, 1])
    pieces = np.stack([np.where(inside, t0, np.nan), np.where(inside, t1, np.nan)], axis=-1)
    return pieces[:, inside.any(axis=0)]


def path_length(segments):
    """Total length of each ray inside the grid."""
    return np.nansum(segments[..., 1] - segments[..., 0], axis=1)


def integrate(origins, directions, segments, field, transfer, samples=256, chunk=1024):
    """Premultiplied RGBA (N, 4) of the emission-absorption integral over the segments
    (front to back), each cut into `samples` equal steps sampled at their midpoints.

    field(points) returns the scalar at world points (NaN where the grid is empty);
    transfer is the scene's transfer_function dict."""
    color = np.asarray(transfer["color"], float)
    opacity = np.asarray(transfer["opacity"], float)
    unit = transfer.get("unit_distance", 1.0)
    accumulated = np.zeros((len(origins), 3))
    transmittance = np.ones(len(origins))
    m = (np.arange(samples) + 0.5) / samples
    for k in range(segments.shape[1]):
        rays = np.nonzero(~np.isnan(segments[:, k, 0]))[0]
        for start in range(0, len(rays), chunk):
            n = rays[start:start + chunk]
            t0, length = segments[n, k, 0], segments[n, k, 1] - segments[n, k, 0]
            t = t0[:, None] + length[:, None] * m
            s = field(origins[n, None, :] + t[..., None] * directions[n, None, :])
            empty = np.isnan(s)
            a = np.clip(np.interp(s, opacity[:, 0], opacity[:, 1]), 0.0, 1.0 - 1e-12)
            a[empty] = 0.0
            step_alpha = -np.expm1(np.log1p(-a) * (length / samples / unit)[:, None])
            c = np.stack([np.interp(s, color[:, 0], color[:, 1 + j]) for j in range(3)], axis=-1)
            c[empty] = 0.0
            inner = np.cumprod(1.0 - step_alpha, axis=1)
            before = np.concatenate([np.ones((len(n), 1)), inner[:, :-1]], axis=1)
            emitted = np.einsum("ns,nsk->nk", before * step_alpha, c)
            accumulated[n] += transmittance[n, None] * emitted
            transmittance[n] *= inner[:, -1]
    return np.concatenate([accumulated, (1.0 - transmittance)[:, None]], axis=1)


def _linear_piece(sa, sb, length, transfer, steps):
    """(premultiplied colour, alpha) of a stretch of ray along which the scalar goes
    linearly from sa to sb over `length`: cut at the transfer functions' nodes, between
    which opacity and colour are linear, so each part is smooth and `steps` midpoints per
    part converge on it however narrow the part. Where the opacity reaches 1 (within 1e-12)
    the ray is opaque at once, in the colour there (scene-format.md)."""
    color = np.asarray(transfer["color"], float)
    opacity = np.asarray(transfer["opacity"], float)
    unit = transfer.get("unit_distance", 1.0)
    level = 1.0 - 1e-12

    def scalar(f):
        return sa + np.asarray(f) * (sb - sa)

    def rgb(s):
        return np.stack([np.interp(s, color[:, 0], color[:, 1 + j]) for j in range(3)], axis=-1)

    breaks = [0.0, 1.0]
    if sb != sa:
        nodes = np.union1d(color[:, 0], opacity[:, 0])
        inside = nodes[(nodes > min(sa, sb)) & (nodes < max(sa, sb))]
        breaks = np.concatenate([[0.0], np.sort((inside - sa) / (sb - sa)), [1.0]])
    accumulated, transmittance = np.zeros(3), 1.0
    for f0, f1 in zip(breaks[:-1], breaks[1:]):
        if not f1 > f0:
            continue
        # The opacity is linear inside the part: its one-sided values at the part's ends
        # (read just inside) tell where it first reaches the level, if it does.
        inner = 1e-12 * (f1 - f0)
        a0, a1 = np.interp(scalar([f0 + inner, f1 - inner]), opacity[:, 0], opacity[:, 1])
        end = f1
        if a0 >= level:
            end = f0
        elif a1 >= level:
            end = f0 + (f1 - f0) * (level - a0) / (a1 - a0)
        if end > f0:
            f = f0 + (end - f0) * (np.arange(steps) + 0.5) / steps
            a = np.clip(np.interp(scalar(f), opacity[:, 0], opacity[:, 1]), 0.0, level)
            step_alpha = -np.expm1(np.log1p(-a) * (length * (end - f0) / steps / unit))
            through = np.cumprod(1.0 - step_alpha)
            before = np.concatenate([[1.0], through[:-1]])
            accumulated += transmittance * (before * step_alpha) @ rgb(scalar(f))
            transmittance *= through[-1]
        if end < f1:
            accumulated += transmittance * rgb(scalar(end))
            return accumulated, 1.0
    return accumulated, 1.0 - transmittance


def integrate_pieces(origins, directions, segments, field, transfer, steps=4096):
    """Premultiplied RGBA (N, 4) of the emission-absorption integral over the segments,
    for a field linear (or constant) along each segment, as a linear field is everywhere
    and a cell-constant field between the cell faces (split_at_planes): the field is read
    at each segment's ends and middle (empty where it is NaN there), and each segment is
    integrated exactly between the transfer functions' nodes (_linear_piece), so narrow
    peaks, steps and layers thinner than any step are exact. Raises if a field is not
    linear along a segment."""
    accumulated = np.zeros((len(origins), 3))
    transmittance = np.ones(len(origins))
    for n in range(len(origins)):
        for k in range(segments.shape[1]):
            t0, t1 = segments[n, k]
            if np.isnan(t0) or not t1 > t0 or transmittance[n] == 0.0:
                continue
            # Just inside the ends: a cell-constant field takes the cell's value there.
            inside = 1e-9 * (t1 - t0)
            ends = origins[n] + np.array([t0 + inside, 0.5 * (t0 + t1), t1 - inside])[:, None] * \
                directions[n]
            s0, sm, s1 = field(ends)
            if np.isnan(sm):
                continue
            if not abs(sm - 0.5 * (s0 + s1)) <= 1e-9 * (abs(s0) + abs(s1) + 1.0):
                raise ValueError("the field is not linear along a segment")
            color, alpha = _linear_piece(s0, s1, t1 - t0, transfer, steps)
            accumulated[n] += transmittance[n] * color
            transmittance[n] *= 1.0 - alpha
    return np.concatenate([accumulated, (1.0 - transmittance)[:, None]], axis=1)


def _moved_rays(camera, origins, directions, distance):
    """The rays moved by +-distance along the image's right and up axes (parallel camera)
    or turned by about +-distance radians towards them (perspective): four (origins,
    directions) pairs."""
    _, up, right = camera_frame(camera)
    moved = []
    for axis in (right, up):
        for sign in (1.0, -1.0):
            if camera.get("parallel_projection", False):
                moved.append((origins + sign * distance * axis, directions))
            else:
                turned = directions + sign * distance * axis
                moved.append((origins, turned / np.linalg.norm(turned, axis=1, keepdims=True)))
    return moved


def _settle_delicate(camera, origins, directions, points, segments, reliable, jitter):
    """Segments and ambiguity of delicate rays, from the rays moved by jitter (see
    expected_image)."""
    scale = np.ptp(points.reshape(-1, 3), axis=0).max()
    distance = jitter * (scale if camera.get("parallel_projection", False) else 1.0)
    moved = [boundary_segments(o, d, points)[:2]
             for o, d in _moved_rays(camera, origins, directions, distance)]
    lengths = np.stack([np.where(ok, path_length(s), np.nan) for s, ok in moved])
    meets = np.where(np.isnan(lengths), np.nan, lengths > 0.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # columns of NaN only
        ambiguous = (np.nanmin(meets, axis=0) != np.nanmax(meets, axis=0)) | (
            np.sum(~np.isnan(lengths), axis=0) < 2)
        agrees = reliable & (np.abs(path_length(segments) - np.nanmean(lengths, axis=0))
                             <= 1e-5 * scale)
    most = max([segments.shape[1]] + [s.shape[1] for s, _ in moved])
    chosen = np.full((len(origins), most, 2), np.nan)
    chosen[agrees, :segments.shape[1]] = segments[agrees]
    done = agrees.copy()
    for s, ok in moved:
        fill = ~done & ok
        chosen[fill, :s.shape[1]] = s[fill]
        done |= fill
    return chosen, ambiguous


def expected_image(scene, points, field, samples=256, jitter=1e-7, planes=None, pieces=False):
    """The exact image of a scene whose grid has the given points and whose field is
    field(points), and the mask of its ambiguous pixels, both H x W.

    Delicate rays (see boundary_segments) are also cast moved by +-jitter (relative to
    the grid size) along the image's right and up axes (parallel camera) or turned by
    +-jitter radians (perspective). Such a pixel is ambiguous when these rays disagree on
    whether they meet the grid at all (the ray lies in a boundary face or passes through a
    silhouette edge). The unmoved ray's segments are used when they are reliable and agree
    with the moved rays, else those of a moved ray (a ray along an edge or through a
    vertex of the boundary). With planes (see split_at_planes), the segments are cut at
    the cell faces of a rectilinear grid first, for fields that jump there. With pieces,
    each segment is integrated exactly as a linear piece (integrate_pieces) instead of at
    `samples` midpoints."""
    camera, (width, height) = scene["camera"], scene["image"]["size"]
    origins, directions = camera_rays(camera, (width, height))
    segments, reliable, delicate = boundary_segments(origins, directions, points)
    ambiguous = np.zeros(len(origins), bool)
    rays = np.nonzero(delicate)[0]
    if len(rays):
        settled, ambiguous[rays] = _settle_delicate(camera, origins[rays], directions[rays],
                                                    points, segments[rays], reliable[rays], jitter)
        most = max(segments.shape[1], settled.shape[1])
        segments = np.pad(segments, ((0, 0), (0, most - segments.shape[1]), (0, 0)),
                          constant_values=np.nan)
        segments[rays] = np.nan
        segments[rays, :settled.shape[1]] = settled
    if planes is not None:
        segments = split_at_planes(origins, directions, segments, planes)
    if pieces:
        rgba = integrate_pieces(origins, directions, segments, field, scene["transfer_function"])
    else:
        rgba = integrate(origins, directions, segments, field, scene["transfer_function"], samples)
    return rgba.reshape(height, width, 4), ambiguous.reshape(height, width)
