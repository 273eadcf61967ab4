// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearRayCamera.h
 * @brief  One ray per pixel with VTK camera conventions, and the matching projection.
 *
 * Internal header of CurvilinearVolume::RayCast. Pixel (i, j) has column i from the left
 * and row j from the bottom (VTK image order) and its ray passes through the pixel centre:
 * with normalised coordinates x = 2(i+0.5)/W - 1, y = 2(j+0.5)/H - 1, a perspective ray
 * starts at the camera position with direction d + x tan(fov/2) aspect r + y tan(fov/2) u,
 * a parallel ray starts at position + x s aspect r + y s u with direction d. Directions are
 * normalised, so the ray parameter t is a world distance. Project() is the inverse mapping
 * used to find which pixels a triangle or a box can cover; it must agree with Ray().
 */
#ifndef vtkCurvilinearRayCamera_h
#define vtkCurvilinearRayCamera_h

#include "vtkCurvilinearTrilinearCell.h"

#include <cmath>

namespace vtkCurvilinear
{

struct RayCamera
{
  Vec3 Position;  // relative to the grid's local origin
  Vec3 Direction; // d, unit
  Vec3 Up;        // u, unit, orthogonal to d
  Vec3 Right;     // r = d x u
  bool Parallel = false;
  double TanHalfAngle = 0.0;  // perspective: tan(view angle / 2)
  double ParallelScale = 1.0; // parallel: half the image height in world units
  double Aspect = 1.0;        // width / height of the viewport
  double WindowCenter[2] = { 0.0, 0.0 };
  int Width = 0;
  int Height = 0;

  /// Sets the frame from VTK camera parameters (position already relative to the origin).
  void SetFrame(const Vec3& position, const Vec3& focalPoint, const Vec3& viewUp)
  {
    this->Position = position;
    this->Direction = Normalized(focalPoint - position);
    const Vec3 up = viewUp - Dot(viewUp, this->Direction) * this->Direction;
    this->Up = Normalized(up);
    this->Right = Cross(this->Direction, this->Up);
  }

  /// Half extents of the image plane at unit distance (perspective) or in world units.
  double HalfHeight() const { return this->Parallel ? this->ParallelScale : this->TanHalfAngle; }
  double HalfWidth() const { return this->HalfHeight() * this->Aspect; }

  void NormalizedCoordinates(int i, int j, double& x, double& y) const
  {
    x = 2.0 * (i + 0.5) / this->Width - 1.0 + this->WindowCenter[0];
    y = 2.0 * (j + 0.5) / this->Height - 1.0 + this->WindowCenter[1];
  }

  void Ray(int i, int j, Vec3& origin, Vec3& direction) const
  {
    double x, y;
    this->NormalizedCoordinates(i, j, x, y);
    const double hx = x * this->HalfWidth(), hy = y * this->HalfHeight();
    if (this->Parallel)
    {
      origin = this->Position + hx * this->Right + hy * this->Up;
      direction = this->Direction;
    }
    else
    {
      origin = this->Position;
      direction = Normalized(this->Direction + hx * this->Right + hy * this->Up);
    }
  }

  /**
   * Continuous pixel coordinates of a point (pixel i spans [i, i+1)). Returns false when a
   * perspective camera sees the point behind or nearly on its eye plane, where the
   * projection says nothing about which pixels can see it.
   */
  bool Project(const Vec3& p, double& px, double& py) const
  {
    const Vec3 q = p - this->Position;
    const double depth = Dot(q, this->Direction);
    double x = Dot(q, this->Right), y = Dot(q, this->Up);
    if (!this->Parallel)
    {
      if (!(depth > 1e-9 * (std::fabs(x) + std::fabs(y)) + 1e-300))
      {
        return false;
      }
      x /= depth;
      y /= depth;
    }
    const double nx = x / this->HalfWidth() - this->WindowCenter[0];
    const double ny = y / this->HalfHeight() - this->WindowCenter[1];
    px = 0.5 * (nx + 1.0) * this->Width;
    py = 0.5 * (ny + 1.0) * this->Height;
    return true;
  }

  /// Depth of a point along the view direction (negative behind the camera).
  double Depth(const Vec3& p) const { return Dot(p - this->Position, this->Direction); }
};

} // namespace vtkCurvilinear

#endif
