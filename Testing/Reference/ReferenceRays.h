// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// ReferenceRays: the rays of the reference renderer cvreference, one per pixel centre,
// exactly as scene-format.md defines them, and their clipping to the grid's bounding box.
//
// Written from the scene format, not from the fast renderer's camera code (see README.md).
#ifndef ReferenceRays_h
#define ReferenceRays_h

class vtkCamera;

/// Dot product and in-place normalisation of 3-vectors.
double ReferenceDot(const double a[3], const double b[3]);
void ReferenceNormalize(double v[3]);

class ReferenceRays
{
public:
  /// VTK camera conventions; view_angle is the vertical field of view.
  ReferenceRays(vtkCamera* camera, int width, int height);

  /**
   * The ray through the centre of pixel (column, rowFromTop), with a unit direction:
   * perspective rays start at the camera position with direction
   * d + x tan(fov/2) (W/H) r + y tan(fov/2) u, parallel rays start at
   * position + x s (W/H) r + y s u with direction d, for x = 2 (column + 0.5) / W - 1 and
   * y = 1 - 2 (rowFromTop + 0.5) / H.
   */
  void Ray(int column, int rowFromTop, double origin[3], double direction[3]) const;

  /// d, the unit view direction (focal point - position).
  const double* GetDirection() const { return this->Direction; }

private:
  int Width, Height;
  bool Parallel;
  double Scale, Tangent;
  double Position[3], Direction[3], Up[3], Right[3];
};

/// The part t >= 0 of a ray inside an axis-aligned box; false when there is none.
bool ReferenceClipToBox(const double origin[3], const double direction[3], const double bounds[6],
  double& tEnter, double& tLeave);

#endif
