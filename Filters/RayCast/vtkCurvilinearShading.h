// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearShading.h
 * @brief  Phong shading of volume samples with the scalar gradient as the normal.
 *
 * Internal header of CurvilinearVolume::RayCast. VTK's volume Phong model, two-sided as in
 * VTK's CPU ray casters: colour * (ambient + sum_l diffuse |N.L| I_l C_l) + sum_l specular
 * |N.H|^power I_l S_l, with the view direction V the camera's (constant over the image, as
 * VTK's CPU mappers use it), H = unit(L + V), and each channel clamped to [0, 1]. A sample
 * whose gradient vanishes has no normal and gets the ambient term alone. Lights are
 * directional (L constant) or positional (L towards the light from the sample).
 */
#ifndef vtkCurvilinearShading_h
#define vtkCurvilinearShading_h

#include "vtkCurvilinearTrilinearCell.h"

#include <array>
#include <cmath>
#include <vector>

namespace vtkCurvilinear
{

struct ShadingLight
{
  bool Positional = false;
  Vec3 ToLight;  // directional: unit vector towards the light
  Vec3 Position; // positional: relative to the grid's local origin
  Vec3 Diffuse;  // diffuse colour times intensity
  Vec3 Specular; // specular colour times intensity
};

struct Shading
{
  bool Enabled = false;
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.2;
  double SpecularPower = 10.0;
  Vec3 ToViewer; // -camera direction
  std::vector<ShadingLight> Lights;

  /**
   * The Phong factors at point p with world gradient g: a colour c is shaded to
   * c * diffuse + specular per channel (then clamped to [0, 1]); gradientScale is the size
   * below which a gradient counts as vanished (ambient only).
   */
  void Factors(
    const Vec3& g, const Vec3& p, double gradientScale, double diffuse[3], double specular[3]) const
  {
    const double length = Norm(g);
    for (int c = 0; c < 3; ++c)
    {
      diffuse[c] = this->Ambient;
      specular[c] = 0.0;
    }
    if (!(length > gradientScale))
    {
      return;
    }
    const Vec3 n = (1.0 / length) * g;
    for (const ShadingLight& light : this->Lights)
    {
      const Vec3 l = light.Positional ? Normalized(light.Position - p) : light.ToLight;
      const double nl = std::fabs(Dot(n, l));
      for (int c = 0; c < 3; ++c)
      {
        diffuse[c] += this->Diffuse * nl * light.Diffuse[c];
      }
      if (this->Specular > 0.0)
      {
        const Vec3 h = Normalized(l + this->ToViewer);
        const double nh = std::fabs(Dot(n, h));
        const double s = this->Specular * Power(nh, this->SpecularPower);
        for (int c = 0; c < 3; ++c)
        {
          specular[c] += s * light.Specular[c];
        }
      }
    }
  }

  /**
   * x^power for x in [0, 1]: by squaring where the power is a whole number up to 1024 (as
   * specular powers mostly are; std::pow was a tenth of a shaded frame), else std::pow.
   */
  static double Power(double x, double power)
  {
    if (!(power >= 0.0 && power <= 1024.0 && power == std::floor(power)))
    {
      return std::pow(x, power);
    }
    double result = 1.0;
    for (unsigned n = static_cast<unsigned>(power); n != 0;)
    {
      if (n & 1u)
      {
        result *= x;
      }
      n >>= 1;
      x = n != 0 ? x * x : x;
    }
    return result;
  }

  /// Shades colour at point p with world gradient g (see Factors).
  std::array<double, 3> Shade(
    const std::array<double, 3>& color, const Vec3& g, const Vec3& p, double gradientScale) const
  {
    double diffuse[3], specular[3];
    this->Factors(g, p, gradientScale, diffuse, specular);
    std::array<double, 3> out;
    for (int c = 0; c < 3; ++c)
    {
      out[c] = std::min(1.0, std::max(0.0, color[c] * diffuse[c] + specular[c]));
    }
    return out;
  }
};

} // namespace vtkCurvilinear

#endif
