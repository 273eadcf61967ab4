// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Copies VTK transfer functions into exact piecewise linear evaluators (see the header).
#include "vtkCurvilinearTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkLookupTable.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vtkCurvilinear
{
namespace
{
/// Functions that are not linear between their nodes are sampled this densely.
constexpr int SampledNodes = 4096;

bool IsLinearNode(double midpoint, double sharpness)
{
  return midpoint == 0.5 && sharpness == 0.0;
}

/// Colours and opacities are used in [0, 1], as VTK's mappers use them; what VTK's
/// evaluation gives outside (out-of-range nodes, CIEDE2000 or Lab overshoot, a NaN from
/// its colour-space conversions) is clamped, NaN to 0.
double ClampUnit(double value)
{
  return value >= 0.0 ? (value <= 1.0 ? value : 1.0) : 0.0;
}

/// The error for node n of a function (what, e.g. "colour"), with its values.
std::string NodeError(const char* what, int n, const double* values, int count, const char* rule)
{
  std::ostringstream message;
  message << "the " << what << " transfer function's node " << n << " is (";
  for (int v = 0; v < count; ++v)
  {
    message << (v ? ", " : "") << values[v];
  }
  message << "); " << rule;
  return message.str();
}
using Color3 = PiecewiseLinear<3>::Value;

/**
 * Samples a function whose colour space is CIEDE2000 segment by segment. VTK searches a
 * shortest colour path per segment once per GetTable call, but again for every entry of
 * a segment whose end colours are nearly equal (0.13 s each: minutes for a full table);
 * there its colours stay within the end colours' difference of them, so such a segment
 * (ends within CloseColors in every channel) is taken as linear in RGB.
 */
void SampleCIEDE2000(
  vtkColorTransferFunction* color, std::vector<double>& x, std::vector<Color3>& y)
{
  constexpr double CloseColors = 0.05;
  const int size = color->GetSize();
  double range[2];
  color->GetRange(range);
  const double width = range[1] - range[0];
  bool tabulated = false; // the previous segment was sampled from VTK, its end included
  for (int n = 0; n < size; ++n)
  {
    double a[6], b[6];
    color->GetNodeValue(n, a);
    const bool last = n + 1 == size;
    if (!last)
    {
      color->GetNodeValue(n + 1, b);
    }
    const bool close = last ||
      (std::fabs(a[1] - b[1]) < CloseColors && std::fabs(a[2] - b[2]) < CloseColors &&
        std::fabs(a[3] - b[3]) < CloseColors);
    if (close || !(b[0] > a[0]))
    {
      if (!(last && tabulated))
      {
        x.push_back(a[0]);
        y.push_back({ ClampUnit(a[1]), ClampUnit(a[2]), ClampUnit(a[3]) });
      }
      tabulated = false;
      continue;
    }
    const int samples = std::max(2, static_cast<int>(SampledNodes * ((b[0] - a[0]) / width)));
    std::vector<double> table(3 * static_cast<std::size_t>(samples));
    color->GetTable(a[0], b[0], samples, table.data());
    // An inner segment's end is the next one's start; at the last node VTK's path ends on
    // its sampled colour, not on the node's, and that is what VTK shows there.
    tabulated = n + 2 == size;
    for (int m = 0; m + (tabulated ? 0 : 1) < samples; ++m)
    {
      x.push_back(a[0] + (b[0] - a[0]) * m / (samples - 1));
      const double* rgb = table.data() + 3 * m;
      y.push_back({ ClampUnit(rgb[0]), ClampUnit(rgb[1]), ClampUnit(rgb[2]) });
    }
  }
}

/**
 * The lookup table vtkDiscretizableColorTransferFunction::Build makes of a discretized
 * CIEDE2000 function (NumberOfValues colours at GetTable's evenly spaced scalars, in 8
 * bits), with the colours from SampleCIEDE2000: VTK fills it with one GetTable call, which
 * searches the colour path again for every entry of a segment whose end colours are nearly
 * equal (21 s for the 256 entries of TestCurvilinearTransferFunction's close colours). For
 * a linear scale without indexed lookup only.
 */
vtkSmartPointer<vtkLookupTable> DiscretizeCIEDE2000(vtkDiscretizableColorTransferFunction* color)
{
  std::vector<double> x;
  std::vector<Color3> y;
  SampleCIEDE2000(color, x, y);
  PiecewiseLinear<3> path;
  path.Set(x, y, true);
  double range[2];
  color->GetRange(range);
  const vtkIdType values = color->GetNumberOfValues();
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetRange(range);
  table->SetNumberOfTableValues(values);
  for (vtkIdType n = 0; n < values; ++n)
  {
    const double s = values > 1 ? range[0] + (range[1] - range[0]) * n / (values - 1)
                                : 0.5 * (range[0] + range[1]);
    const Color3 rgb = path.Evaluate(s);
    table->SetTableValue(n, rgb[0], rgb[1], rgb[2], 1.0);
  }
  table->BuildSpecialColors();
  return table;
}
} // namespace

//------------------------------------------------------------------------------
template <int Channels>
void PiecewiseLinear<Channels>::Set(std::vector<double> x, std::vector<Value> y, bool clamping)
{
  if (x.empty())
  {
    // No nodes: zero everywhere.
    x.push_back(0.0);
    y.push_back(Value{});
    clamping = false;
  }
  this->X = std::move(x);
  this->Y = std::move(y);
  this->BreakPositions = this->X;
  this->Below = clamping ? this->Y.front() : Value{};
  this->Above = clamping ? this->Y.back() : Value{};
  const double width = this->X.back() - this->X.front();
  this->BucketScale = width > 0.0 ? Buckets / width : 0.0;
  this->BucketSegment.assign(Buckets, 0);
  std::size_t segment = 0;
  for (int b = 0; b < Buckets; ++b)
  {
    const double edge = this->X.front() + b * (width / Buckets);
    while (segment + 2 < this->X.size() && this->X[segment + 1] <= edge)
    {
      ++segment;
    }
    this->BucketSegment[b] = segment;
  }
}

//------------------------------------------------------------------------------
template <int Channels>
double PiecewiseLinear<Channels>::Maximum(double low, double high, int c) const
{
  double best = std::max(this->Evaluate(low)[c], this->Evaluate(high)[c]);
  const auto first = std::upper_bound(this->X.begin(), this->X.end(), low);
  for (auto it = first; it != this->X.end() && *it <= high; ++it)
  {
    const std::size_t node = static_cast<std::size_t>(it - this->X.begin());
    best = std::max(best, this->Y[node][c]);
    // Where nodes share an x (a step), the value just before the step counts too.
    if (node > 0 && this->X[node - 1] == *it)
    {
      best = std::max(best, this->Y[node - 1][c]);
    }
  }
  return best;
}

template class PiecewiseLinear<1>;
template class PiecewiseLinear<3>;

//------------------------------------------------------------------------------
std::string TransferFunction::SetColor(vtkColorTransferFunction* color)
{
  std::vector<double> x;
  std::vector<PiecewiseLinear<3>::Value> y;
  const int size = color ? color->GetSize() : 0;
  const bool ciede2000 = size > 0 && color->GetColorSpace() == VTK_CTF_LAB_CIEDE2000;
  std::vector<double> breaks; // the control points, sampled or not
  // Checked before VTK evaluates anything: a non-finite scalar gives a non-finite range,
  // on which vtkDiscretizableColorTransferFunction asserts.
  for (int n = 0; n < size; ++n)
  {
    double node[6];
    color->GetNodeValue(n, node);
    if (!std::isfinite(node[0]) || !std::isfinite(node[1]) || !std::isfinite(node[2]) ||
      !std::isfinite(node[3]))
    {
      return NodeError("colour", n, node, 4, "the scalar and r, g, b must be finite");
    }
    breaks.push_back(node[0]);
    // VTK refuses a midpoint or sharpness outside [0, 1] when a node is added, but lets a
    // NaN through, on which its evaluation crashes.
    if (!(node[4] >= 0.0 && node[4] <= 1.0 && node[5] >= 0.0 && node[5] <= 1.0))
    {
      return NodeError("colour", n, node, 6, "the midpoint and sharpness must be in [0, 1]");
    }
    // VTK's CIEDE2000 path search indexes a table of in-gamut colours: outside [0, 1] it
    // crashes or runs for minutes.
    if (ciede2000 &&
      !(ClampUnit(node[1]) == node[1] && ClampUnit(node[2]) == node[2] &&
        ClampUnit(node[3]) == node[3]))
    {
      return NodeError(
        "colour", n, node, 4, "in the CIEDE2000 colour space r, g, b must be in [0, 1]");
    }
  }
  bool linear = size > 0 && color->GetColorSpace() == VTK_CTF_RGB &&
    color->GetScale() == VTK_CTF_LINEAR && !color->IsA("vtkDiscretizableColorTransferFunction");
  for (int n = 0; linear && n < size; ++n)
  {
    double node[6];
    color->GetNodeValue(n, node);
    linear = IsLinearNode(node[4], node[5]);
    x.push_back(node[0]);
    y.push_back({ ClampUnit(node[1]), ClampUnit(node[2]), ClampUnit(node[3]) });
  }
  if (size > 0 && !linear)
  {
    // Colour spaces other than RGB, discretized maps, midpoint/sharpness edits: sample the
    // function as VTK evaluates it. GetTable evaluates it in one pass (GetColor would
    // search CIEDE2000's colour path again for every sample, 0.15 s each); it is not
    // virtual, so a discretized or indexed map, whose GetColor differs, is asked per
    // sample, and so is a logarithmic one, which GetTable samples at other scalars.
    x.clear();
    y.clear();
    double range[2];
    color->GetRange(range);
    auto* discretizable = vtkDiscretizableColorTransferFunction::SafeDownCast(color);
    const bool discretized = discretizable && discretizable->GetDiscretize();
    const bool indexed = color->GetIndexedLookup();
    const bool tabulate = !indexed && color->GetScale() == VTK_CTF_LINEAR && !discretized;
    // A discretized map's table has NumberOfValues entries: 8-bit RGB tells at most 2^24
    // apart, VTK's build of a negative count ends the process (bad_array_new_length) and
    // an empty table gives colours that are in no node.
    constexpr vtkIdType MostValues = 1 << 24;
    const vtkIdType values = discretized ? discretizable->GetNumberOfValues() : 1;
    if (!(values >= 1 && values <= MostValues))
    {
      return "the discretized colour transfer function has NumberOfValues " +
        std::to_string(values) + "; it must be 1 to " + std::to_string(MostValues);
    }
    // UseLogScale keeps the map's own lookup table logarithmic whatever its scale says.
    const bool logarithmic =
      color->GetScale() != VTK_CTF_LINEAR || (discretizable && discretizable->GetUseLogScale());
    if (ciede2000 && (logarithmic || (indexed && !discretized)))
    {
      return "the colour transfer function uses the CIEDE2000 colour space with a "
             "logarithmic scale or indexed lookup, which VTK evaluates at 0.15 s per value; "
             "use a linear scale, or another colour space";
    }
    // A discretized (not indexed) map is its lookup table; VTK's own build of it can take
    // minutes in CIEDE2000, so that one is built here.
    const vtkSmartPointer<vtkLookupTable> discrete =
      ciede2000 && discretized && !indexed ? DiscretizeCIEDE2000(discretizable) : nullptr;
    if (ciede2000 && tabulate)
    {
      SampleCIEDE2000(color, x, y);
    }
    else
    {
      std::vector<double> table(3 * SampledNodes);
      if (tabulate)
      {
        color->GetTable(range[0], range[1], SampledNodes, table.data());
      }
      for (int n = 0; n < SampledNodes; ++n)
      {
        const double s = range[0] + (range[1] - range[0]) * n / (SampledNodes - 1);
        double* rgb = table.data() + 3 * n;
        if (discrete)
        {
          discrete->GetColor(s, rgb);
        }
        else if (!tabulate)
        {
          color->GetColor(s, rgb);
        }
        x.push_back(s);
        y.push_back({ ClampUnit(rgb[0]), ClampUnit(rgb[1]), ClampUnit(rgb[2]) });
      }
    }
  }
  const bool clamping = color && color->GetClamping();
  this->Color.Set(x, y, clamping);
  if (size > 0)
  {
    this->Color.SetBreaks(std::move(breaks));
  }
  if (color && clamping && size > 0)
  {
    PiecewiseLinear<3>::Value below = y.front(), above = y.back();
    if (color->GetUseBelowRangeColor())
    {
      const double* c = color->GetBelowRangeColor();
      below = { ClampUnit(c[0]), ClampUnit(c[1]), ClampUnit(c[2]) };
    }
    if (color->GetUseAboveRangeColor())
    {
      const double* c = color->GetAboveRangeColor();
      above = { ClampUnit(c[0]), ClampUnit(c[1]), ClampUnit(c[2]) };
    }
    this->Color.SetOutOfRangeValues(below, above);
  }
  return std::string();
}

//------------------------------------------------------------------------------
namespace
{
/// Copies a piecewise function's nodes, values clamped to [0, 1]; an error, copying
/// nothing, unless every node's scalar and value are finite.
std::string CopyPiecewise(vtkPiecewiseFunction* function, const char* what, std::vector<double>& x,
  std::vector<PiecewiseLinear<1>::Value>& y, std::vector<double>& breaks)
{
  const int size = function ? function->GetSize() : 0;
  bool linear = true;
  for (int n = 0; n < size; ++n)
  {
    double node[4];
    function->GetNodeValue(n, node);
    if (!std::isfinite(node[0]) || !std::isfinite(node[1]))
    {
      x.clear();
      y.clear();
      return NodeError(what, n, node, 2, "the scalar and the value must be finite");
    }
    if (!(node[2] >= 0.0 && node[2] <= 1.0 && node[3] >= 0.0 && node[3] <= 1.0))
    {
      x.clear();
      y.clear();
      return NodeError(what, n, node, 4, "the midpoint and sharpness must be in [0, 1]");
    }
    linear = linear && IsLinearNode(node[2], node[3]);
    x.push_back(node[0]);
    y.push_back({ ClampUnit(node[1]) });
  }
  breaks = x;
  if (size > 0 && !linear)
  {
    const double low = x.front(), high = x.back();
    x.clear();
    y.clear();
    for (int n = 0; n < SampledNodes; ++n)
    {
      const double s = low + (high - low) * n / (SampledNodes - 1);
      x.push_back(s);
      y.push_back({ ClampUnit(function->GetValue(s)) });
    }
  }
  return std::string();
}
} // namespace

//------------------------------------------------------------------------------
std::string TransferFunction::SetGray(vtkPiecewiseFunction* gray)
{
  std::vector<double> x;
  std::vector<PiecewiseLinear<1>::Value> y;
  std::vector<double> breaks;
  const std::string error = CopyPiecewise(gray, "gray", x, y, breaks);
  if (!error.empty())
  {
    return error;
  }
  std::vector<PiecewiseLinear<3>::Value> rgb;
  for (const auto& value : y)
  {
    rgb.push_back({ value[0], value[0], value[0] });
  }
  this->Color.Set(x, rgb, gray && gray->GetClamping());
  if (!breaks.empty())
  {
    this->Color.SetBreaks(std::move(breaks));
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string TransferFunction::SetOpacity(vtkPiecewiseFunction* opacity)
{
  std::vector<double> x;
  std::vector<PiecewiseLinear<1>::Value> y;
  std::vector<double> breaks;
  const std::string error = CopyPiecewise(opacity, "opacity", x, y, breaks);
  if (!error.empty())
  {
    return error;
  }
  this->Opacity.Set(x, y, opacity && opacity->GetClamping());
  if (!breaks.empty())
  {
    this->Opacity.SetBreaks(std::move(breaks));
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string TransferFunction::Set(vtkVolumeProperty* property)
{
  const std::string error = property->GetColorChannels(0) == 1
    ? this->SetGray(property->GetGrayTransferFunction(0))
    : this->SetColor(property->GetRGBTransferFunction(0));
  return error.empty() ? this->SetOpacity(property->GetScalarOpacity(0)) : error;
}

} // namespace vtkCurvilinear
