// Copies VTK transfer functions into exact piecewise linear evaluators (see the header).
#include "vtkCurvilinearTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>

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
void TransferFunction::SetColor(vtkColorTransferFunction* color)
{
  std::vector<double> x;
  std::vector<PiecewiseLinear<3>::Value> y;
  const int size = color ? color->GetSize() : 0;
  bool linear = size > 0 && color->GetColorSpace() == VTK_CTF_RGB &&
    !color->IsA("vtkDiscretizableColorTransferFunction");
  for (int n = 0; linear && n < size; ++n)
  {
    double node[6];
    color->GetNodeValue(n, node);
    linear = IsLinearNode(node[4], node[5]);
    x.push_back(node[0]);
    y.push_back({ node[1], node[2], node[3] });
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
      y.push_back({ rgb[0], rgb[1], rgb[2] });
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
      below = { c[0], c[1], c[2] };
    }
    if (color->GetUseAboveRangeColor())
    {
      const double* c = color->GetAboveRangeColor();
      above = { c[0], c[1], c[2] };
    }
    this->Color.SetOutOfRangeValues(below, above);
  }
}

//------------------------------------------------------------------------------
namespace
{
void CopyPiecewise(vtkPiecewiseFunction* function, std::vector<double>& x,
  std::vector<PiecewiseLinear<1>::Value>& y)
{
  const int size = function ? function->GetSize() : 0;
  bool linear = true;
  for (int n = 0; n < size; ++n)
  {
    double node[4];
    function->GetNodeValue(n, node);
    linear = linear && IsLinearNode(node[2], node[3]);
    x.push_back(node[0]);
    y.push_back({ node[1] });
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
      y.push_back({ function->GetValue(s) });
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
void TransferFunction::SetGray(vtkPiecewiseFunction* gray)
{
  std::vector<double> x;
  std::vector<PiecewiseLinear<1>::Value> y;
  CopyPiecewise(gray, x, y);
  std::vector<PiecewiseLinear<3>::Value> rgb;
  for (const auto& value : y)
  {
    rgb.push_back({ value[0], value[0], value[0] });
  }
  this->Color.Set(x, rgb, gray && gray->GetClamping());
}

//------------------------------------------------------------------------------
void TransferFunction::SetOpacity(vtkPiecewiseFunction* opacity)
{
  std::vector<double> x;
  std::vector<PiecewiseLinear<1>::Value> y;
  CopyPiecewise(opacity, x, y);
  this->Opacity.Set(x, y, opacity && opacity->GetClamping());
}

} // namespace vtkCurvilinear
