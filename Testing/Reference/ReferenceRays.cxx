// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Camera rays and box clipping for the reference renderer (see the header).
#include "ReferenceRays.h"

#include "vtkCamera.h"

#include <algorithm>
#include <cmath>
#include <limits>

//------------------------------------------------------------------------------
double ReferenceDot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

//------------------------------------------------------------------------------
void ReferenceNormalize(double v[3])
{
  const double length = std::sqrt(ReferenceDot(v, v));
  for (int i = 0; i < 3; ++i)
  {
    v[i] /= length;
  }
}

//------------------------------------------------------------------------------
ReferenceRays::ReferenceRays(vtkCamera* camera, int width, int height)
  : Width(width)
  , Height(height)
  , Parallel(camera->GetParallelProjection() != 0)
  , Scale(camera->GetParallelScale())
  , Tangent(std::tan(0.5 * camera->GetViewAngle() * std::acos(-1.0) / 180.0))
{
  camera->GetPosition(this->Position);
  double focal[3], up[3];
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  for (int i = 0; i < 3; ++i)
  {
    this->Direction[i] = focal[i] - this->Position[i];
  }
  ReferenceNormalize(this->Direction);
  const double along = ReferenceDot(up, this->Direction);
  for (int i = 0; i < 3; ++i)
  {
    this->Up[i] = up[i] - along * this->Direction[i];
  }
  ReferenceNormalize(this->Up);
  this->Right[0] = this->Direction[1] * this->Up[2] - this->Direction[2] * this->Up[1];
  this->Right[1] = this->Direction[2] * this->Up[0] - this->Direction[0] * this->Up[2];
  this->Right[2] = this->Direction[0] * this->Up[1] - this->Direction[1] * this->Up[0];
}

//------------------------------------------------------------------------------
void ReferenceRays::Ray(int column, int rowFromTop, double origin[3], double direction[3]) const
{
  const double aspect = static_cast<double>(this->Width) / this->Height;
  const double x = 2.0 * (column + 0.5) / this->Width - 1.0;
  const double y = 1.0 - 2.0 * (rowFromTop + 0.5) / this->Height;
  for (int i = 0; i < 3; ++i)
  {
    if (this->Parallel)
    {
      origin[i] = this->Position[i] + x * this->Scale * aspect * this->Right[i] +
        y * this->Scale * this->Up[i];
      direction[i] = this->Direction[i];
    }
    else
    {
      origin[i] = this->Position[i];
      direction[i] = this->Direction[i] + x * this->Tangent * aspect * this->Right[i] +
        y * this->Tangent * this->Up[i];
    }
  }
  ReferenceNormalize(direction);
}

//------------------------------------------------------------------------------
bool ReferenceClipToBox(const double origin[3], const double direction[3], const double bounds[6],
  double& tEnter, double& tLeave)
{
  tEnter = 0.0;
  tLeave = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    if (direction[a] == 0.0)
    {
      if (origin[a] < bounds[2 * a] || origin[a] > bounds[2 * a + 1])
      {
        return false;
      }
      continue;
    }
    double t0 = (bounds[2 * a] - origin[a]) / direction[a];
    double t1 = (bounds[2 * a + 1] - origin[a]) / direction[a];
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    tEnter = std::max(tEnter, t0);
    tLeave = std::min(tLeave, t1);
  }
  return tLeave > tEnter;
}
