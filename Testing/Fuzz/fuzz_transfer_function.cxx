// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: transfer functions and shading handed to vtkCurvilinearRayCaster through a
// vtkVolumeProperty. The bytes give the colour function (RGB or gray; none, one or many
// nodes; in any order, with duplicate, NaN or infinite scalars and values out of [0, 1];
// midpoint/sharpness edits; colour space; clamping; below/above-range colours; the
// discretizable subclass), the opacity function likewise, the unit distance, the Phong
// coefficients and the blend mode; a fixed small grid is rendered. Every render must fail
// with a message or give an image without NaN whose alpha is in [0, 1]; skipping on and
// off must agree. Colours are checked against [0, alpha] only when every node is valid.
#include "FuzzCommon.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDiscretizableColorTransferFunction.h"

using namespace curvilinear_fuzz;

namespace
{
constexpr double Scalars[] = { 0.0, 0.25, 0.5, 0.75, 1.0, 0.5, -1.0, 2.0, 1e300, -1e300, HUGE_VAL,
  -HUGE_VAL, NAN, 1e-310, 0.3333 };
constexpr double Values[] = { 0.0, 0.2, 0.5, 0.8, 1.0, 1.0, -0.5, 1.5, NAN, HUGE_VAL, 1e300, 0.05 };
constexpr double Shapes[] = { 0.5, 0.0, 0.0, 1.0, 0.25, 0.99, -1.0, NAN };

bool InUnitRange(double v)
{
  return v >= 0.0 && v <= 1.0;
}

/// Adds up to 7 nodes; returns whether every value added is in [0, 1].
bool FillOpacity(Bytes& in, vtkPiecewiseFunction* function)
{
  bool valid = true;
  function->SetAllowDuplicateScalars(in.Flag());
  function->SetClamping(in.Flag());
  const int nodes = in.Pick(8);
  for (int n = 0; n < nodes; ++n)
  {
    const double x = in.From(Scalars), y = in.From(Values);
    const bool shaped = in.Pick(4) == 0;
    const double midpoint = shaped ? in.From(Shapes) : 0.5;
    const double sharpness = shaped ? in.From(Shapes) : 0.0;
    function->AddPoint(x, y, midpoint, sharpness);
    valid = valid && InUnitRange(y) && std::isfinite(x);
  }
  return valid;
}

bool FillColor(Bytes& in, vtkColorTransferFunction* function)
{
  bool valid = true;
  function->SetAllowDuplicateScalars(in.Flag());
  function->SetClamping(in.Flag());
  function->SetColorSpace(in.Pick(6));
  if (in.Pick(4) == 0)
  {
    const double r = in.From(Values), g = in.From(Values), b = in.From(Values);
    function->SetBelowRangeColor(r, g, b);
    function->UseBelowRangeColorOn();
    function->SetAboveRangeColor(b, 0.5, 0.5);
    function->UseAboveRangeColorOn();
    const double* below = function->GetBelowRangeColor();
    const double* above = function->GetAboveRangeColor();
    for (int c = 0; c < 3; ++c)
    {
      valid = valid && InUnitRange(below[c]) && InUnitRange(above[c]);
    }
  }
  const int nodes = in.Pick(8);
  for (int n = 0; n < nodes; ++n)
  {
    const double x = in.From(Scalars);
    const double r = in.From(Values), g = in.From(Values), b = in.From(Values);
    const bool shaped = in.Pick(4) == 0;
    const double midpoint = shaped ? in.From(Shapes) : 0.5;
    const double sharpness = shaped ? in.From(Shapes) : 0.0;
    function->AddRGBPoint(x, r, g, b, midpoint, sharpness);
    valid = valid && std::isfinite(x) && InUnitRange(r) && InUnitRange(g) && InUnitRange(b);
  }
  return valid;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  QuietVTK();
  static vtkSmartPointer<vtkStructuredGrid> grid = MakeTestGrid(6, 5, 4);
  Bytes in(data, size);
  vtkNew<vtkVolumeProperty> property;
  bool valid = true;
  if (in.Pick(3) == 0)
  {
    vtkNew<vtkPiecewiseFunction> gray;
    valid = FillOpacity(in, gray) && valid;
    property->SetColor(gray);
  }
  else
  {
    vtkSmartPointer<vtkColorTransferFunction> color;
    if (in.Pick(4) == 0)
    {
      auto discretized = vtkSmartPointer<vtkDiscretizableColorTransferFunction>::New();
      discretized->SetDiscretize(in.Flag());
      discretized->SetNumberOfValues(in.Pick(303) - 2); // -2 to 300: 0 and below refused
      color = discretized;
    }
    else
    {
      color = vtkSmartPointer<vtkColorTransferFunction>::New();
    }
    valid = FillColor(in, color) && valid;
    property->SetColor(color);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  FillOpacity(in, opacity); // opacities outside [0, 1] are clamped by the caster
  property->SetScalarOpacity(opacity);
  static const double distances[] = { 1.0, 0.2, 1e-300, 1e300, 0.0, -1.0, NAN, HUGE_VAL };
  property->SetScalarOpacityUnitDistance(in.From(distances));
  property->SetShade(in.Flag());
  static const double coefficients[] = { 0.1, 0.7, 0.0, 1.0, 0.2, 2.0, -1.0, NAN };
  static const double powers[] = { 10.0, 0.0, 1.0, 128.0, 1e300, -5.0, NAN };
  property->SetAmbient(in.From(coefficients));
  property->SetDiffuse(in.From(coefficients));
  property->SetSpecular(in.From(coefficients));
  property->SetSpecularPower(in.From(powers));
  for (const double v : { property->GetAmbient(), property->GetDiffuse(), property->GetSpecular() })
  {
    valid = valid && InUnitRange(v);
  }
  valid =
    valid && std::isfinite(property->GetSpecularPower()) && property->GetSpecularPower() >= 0.0;

  auto camera = MakeTestCamera();
  vtkNew<vtkCallbackCommand> ignore; // errors are expected; the checks read GetErrorMessage()
  const int blend = in.Pick(3);
  const bool cells = in.Pick(3) == 0;
  vtkSmartPointer<vtkCurvilinearRayCaster> casters[2];
  for (int skipping = 0; skipping < 2; ++skipping)
  {
    auto& caster = casters[skipping];
    caster = vtkSmartPointer<vtkCurvilinearRayCaster>::New();
    caster->AddObserver(vtkCommand::ErrorEvent, ignore);
    caster->SetInputData(grid);
    caster->SetArrayName(cells ? "c" : "f");
    caster->SetArrayAssociation(
      cells ? vtkDataObject::FIELD_ASSOCIATION_CELLS : vtkDataObject::FIELD_ASSOCIATION_POINTS);
    caster->SetVolumeProperty(property);
    caster->SetCamera(camera);
    caster->SetImageSize(7, 6);
    caster->SetBlendMode(blend);
    caster->SetEmptySpaceSkipping(skipping == 1);
  }
  const Outcome plainOutcome = RenderAndCheck(casters[0], valid);
  const Outcome skippedOutcome = RenderAndCheck(casters[1], valid);
  if (plainOutcome == Outcome::Aborted || skippedOutcome == Outcome::Aborted)
  {
    return 0;
  }
  const bool plain = plainOutcome == Outcome::Rendered;
  const bool skipped = skippedOutcome == Outcome::Rendered;
  if (plain != skipped)
  {
    Violation("skipping on and off disagree on whether the property can be rendered");
  }
  if (plain)
  {
    const float* a = casters[0]->GetImage()->GetPointer(0);
    const float* b = casters[1]->GetImage()->GetPointer(0);
    for (vtkIdType v = 0; v < casters[0]->GetImage()->GetNumberOfValues(); ++v)
    {
      if (!(std::fabs(a[v] - b[v]) <= 1e-5f))
      {
        Violation("skipping changes value " + std::to_string(v) + ": " + std::to_string(a[v]) +
          " against " + std::to_string(b[v]));
      }
    }
  }
  return 0;
}
