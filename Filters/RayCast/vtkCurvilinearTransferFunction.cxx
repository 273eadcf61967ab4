// Copies VTK transfer functions into exact piecewise linear evaluators (see the header).
#include "vtkCurvilinearTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"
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
    // VTK refuses a midpoint or sharpness outside [0, 1] when a node is added, but lets a
    // NaN through, on which its evaluation crashes.
    if (!(node[4] >= 0.0 && node[4] <= 1.0 && node[5] >= 0.0 && node[5] <= 1.0))
    {
      return NodeError("colour", n, node, 6, "the midpoint and sharpness must be in [0, 1]");
    }
  }
  bool linear = size > 0 && color->GetColorSpace() == VTK_CTF_RGB &&
    !color->IsA("vtkDiscretizableColorTransferFunction");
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
    // function as VTK evaluates it (GetColor is virtual, so subclasses are honoured).
    x.clear();
    y.clear();
    double range[2];
    color->GetRange(range);
    for (int n = 0; n < SampledNodes; ++n)
    {
      const double s = range[0] + (range[1] - range[0]) * n / (SampledNodes - 1);
      double rgb[3];
      color->GetColor(s, rgb);
      x.push_back(s);
      y.push_back({ ClampUnit(rgb[0]), ClampUnit(rgb[1]), ClampUnit(rgb[2]) });
    }
  }
  const bool clamping = color && color->GetClamping();
  this->Color.Set(x, y, clamping);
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
std::string CopyPiecewise(vtkPiecewiseFunction* function, const char* what,
  std::vector<double>& x, std::vector<PiecewiseLinear<1>::Value>& y)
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
  const std::string error = CopyPiecewise(gray, "gray", x, y);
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
  return std::string();
}

//------------------------------------------------------------------------------
std::string TransferFunction::SetOpacity(vtkPiecewiseFunction* opacity)
{
  std::vector<double> x;
  std::vector<PiecewiseLinear<1>::Value> y;
  const std::string error = CopyPiecewise(opacity, "opacity", x, y);
  if (!error.empty())
  {
    return error;
  }
  this->Opacity.Set(x, y, opacity && opacity->GetClamping());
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
