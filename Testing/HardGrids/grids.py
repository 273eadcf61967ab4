# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Hard curvilinear grids for the robustness tests, built with VTK and written as .vts.

Points are numpy arrays of shape (nk, nj, ni, 3) (i fastest, as VTK stores them). Every
generator returns such an array; `write_grid` turns it, with point or cell arrays and
optional blanking, into a .vts file. Nothing here renders: the tests decide the views.
"""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkDataSetAttributes, vtkStructuredGrid
from vtkmodules.vtkIOXML import vtkXMLStructuredGridWriter

HIDDENPOINT = vtkDataSetAttributes.HIDDENPOINT  # 2
HIDDENCELL = vtkDataSetAttributes.HIDDENCELL  # 32


def box(xs, ys, zs):
    """Rectilinear grid with the given coordinate lines."""
    z, y, x = np.meshgrid(zs, ys, xs, indexing="ij")
    return np.stack([x, y, z], axis=-1).astype(np.float64)


def annulus(r_inner, r_outer, z0, z1, n_theta, n_r, n_z, seam="exact", span=2 * np.pi,
            start=0.0):
    """Hollow cylinder (O-grid) with i around the axis from angle `start`, j outwards, k
    along z.

    With span 2 pi the points i = 0 and i = n_theta - 1 coincide: exactly for
    seam="exact", and only up to the rounding of cos/sin(2 pi) (about 1e-15) for
    seam="rounded". A smaller span gives a C-shaped sector (no seam).
    """
    theta = start + np.linspace(0.0, span, n_theta)
    r = np.linspace(r_inner, r_outer, n_r)
    z = np.linspace(z0, z1, n_z)
    zz, rr, tt = np.meshgrid(z, r, theta, indexing="ij")
    points = np.stack([rr * np.cos(tt), rr * np.sin(tt), zz], axis=-1)
    if span == 2 * np.pi and seam == "exact":
        points[:, :, -1] = points[:, :, 0]
    return points


def sphere_shell(r_inner, r_outer, n_azimuth, n_polar, n_r):
    """Spherical shell: i azimuth (exact periodic seam), j polar angle from the +z pole to
    the -z pole, k radius. The layers j = 0 and j = n_polar - 1 collapse to points on the
    z axis, so the cells touching them have a zero Jacobian along a whole face."""
    azimuth = np.linspace(0.0, 2 * np.pi, n_azimuth)
    polar = np.linspace(0.0, np.pi, n_polar)
    r = np.linspace(r_inner, r_outer, n_r)
    rr, pp, aa = np.meshgrid(r, polar, azimuth, indexing="ij")
    points = np.stack(
        [rr * np.sin(pp) * np.cos(aa), rr * np.sin(pp) * np.sin(aa), rr * np.cos(pp)], axis=-1)
    points[:, :, -1] = points[:, :, 0]
    points[:, 0, :, :2] = 0.0
    points[:, -1, :, :2] = 0.0
    return points


def twisted(width, height, n_xy, n_z, degrees_per_layer):
    """Square column whose k-th layer is turned about the z axis by k * degrees_per_layer:
    every cell is a non-planar (twisted) hexahedron with bilinear side faces."""
    side = np.linspace(-width / 2, width / 2, n_xy)
    points = box(side, side, np.linspace(0.0, height, n_z))
    angle = np.radians(degrees_per_layer) * np.arange(n_z)[:, None, None]
    x, y = points[..., 0].copy(), points[..., 1].copy()
    points[..., 0] = np.cos(angle) * x - np.sin(angle) * y
    points[..., 1] = np.sin(angle) * x + np.cos(angle) * y
    return points


def geometric_layers(thickness, first, n):
    """n + 1 coordinates from 0 to thickness, the first step `first`, growing geometrically."""
    low, high = 1.0, 10.0
    for _ in range(200):  # bisection on the growth ratio
        ratio = 0.5 * (low + high)
        total = first * (ratio ** n - 1.0) / (ratio - 1.0)
        low, high = (ratio, high) if total < thickness else (low, ratio)
    steps = first * ratio ** np.arange(n)
    return np.concatenate([[0.0], np.cumsum(steps * thickness / steps.sum())])


def corner_jacobians(points):
    """Jacobian determinants at the eight corners of every cell, shape (8, nk-1, nj-1, ni-1)."""
    p = points
    nk, nj, ni = (n - 1 for n in p.shape[:3])
    corners = []
    for a in (0, 1):
        for b in (0, 1):
            for c in (0, 1):
                # Corner (i + a, j + b, k + c): its edges along i, j and k.
                along_i = p[c:nk + c, b:nj + b, 1:] - p[c:nk + c, b:nj + b, :-1]
                along_j = p[c:nk + c, 1:, a:ni + a] - p[c:nk + c, :-1, a:ni + a]
                along_k = p[1:, b:nj + b, a:ni + a] - p[:-1, b:nj + b, a:ni + a]
                corners.append(np.einsum("...k,...k", along_i, np.cross(along_j, along_k)))
    return np.stack(corners)


def describe_cells(points):
    """Counts of collapsed cells (a corner with a zero Jacobian) and folded cells (corner
    Jacobians of both signs), for the test logs."""
    jacobians = corner_jacobians(points)
    tiny = 1e-12 * np.abs(jacobians).max()
    collapsed = int(np.any(np.abs(jacobians) <= tiny, axis=0).sum())
    folded = int((np.any(jacobians < -tiny, axis=0) & np.any(jacobians > tiny, axis=0)).sum())
    return f"{jacobians[0].size} cells, {collapsed} collapsed, {folded} folded"


def write_grid(path, points, point_type=np.float64, point_arrays=None, cell_arrays=None,
               hidden_points=None, hidden_cells=None):
    """Writes a .vts. point_arrays/cell_arrays map names to (values, numpy type); values
    are shaped like the points (without the last axis) or like the cells. hidden_points
    and hidden_cells are boolean masks written as vtkGhostType (HIDDENPOINT/HIDDENCELL)."""
    nk, nj, ni, _ = points.shape
    grid = vtkStructuredGrid()
    grid.SetDimensions(ni, nj, nk)
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points.reshape(-1, 3), point_type),
                                    deep=True))
    grid.SetPoints(vtk_points)
    for attributes, arrays in ((grid.GetPointData(), point_arrays),
                               (grid.GetCellData(), cell_arrays)):
        for name, (values, value_type) in (arrays or {}).items():
            array = numpy_to_vtk(np.ascontiguousarray(values.ravel(), value_type), deep=True)
            array.SetName(name)
            attributes.AddArray(array)
    for attributes, mask, flag in ((grid.GetPointData(), hidden_points, HIDDENPOINT),
                                   (grid.GetCellData(), hidden_cells, HIDDENCELL)):
        if mask is not None:
            ghosts = numpy_to_vtk(np.where(mask.ravel(), flag, 0).astype(np.uint8), deep=True)
            ghosts.SetName(vtkDataSetAttributes.GhostArrayName())
            attributes.AddArray(ghosts)
    writer = vtkXMLStructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(grid)
    writer.SetDataModeToBinary()  # inline: no appended data (see platform.md on libexpat)
    if not writer.Write():
        raise RuntimeError(f"cannot write {path}")
