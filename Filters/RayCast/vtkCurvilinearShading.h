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

  /// Shades colour at point p with world gradient g; gradientScale is the size below
  /// which a gradient counts as vanished.
  std::array<double, 3> Shade(
    const std::array<double, 3>& color, const Vec3& g, const Vec3& p, double gradientScale) const
  {
    const double length = Norm(g);
    std::array<double, 3> out;
    if (!(length > gradientScale))
    {
      for (int c = 0; c < 3; ++c)
      {
        out[c] = std::min(1.0, color[c] * this->Ambient);
      }
      return out;
    }
    const Vec3 n = (1.0 / length) * g;
    Vec3 diffuse(this->Ambient, this->Ambient, this->Ambient);
    Vec3 specular;
    for (const ShadingLight& light : this->Lights)
    {
      const Vec3 l = light.Positional ? Normalized(light.Position - p) : light.ToLight;
      const double nl = std::fabs(Dot(n, l));
      diffuse = diffuse + (this->Diffuse * nl) * light.Diffuse;
      if (this->Specular > 0.0)
      {
        const Vec3 h = Normalized(l + this->ToViewer);
        const double nh = std::fabs(Dot(n, h));
        specular = specular + (this->Specular * std::pow(nh, this->SpecularPower)) * light.Specular;
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      out[c] = std::min(1.0, std::max(0.0, color[c] * diffuse[c] + specular[c]));
    }
    return out;
  }
};

} // namespace vtkCurvilinear

#endif
