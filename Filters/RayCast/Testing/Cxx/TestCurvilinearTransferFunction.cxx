// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the copy of VTK's colour transfer functions into the caster's evaluator:
// in every colour space (with a midpoint and sharpness edit) the copy follows VTK's own
// table; CIEDE2000 functions with nearly equal neighbouring colours, on which VTK's path
// search takes 0.13 s per value, are copied in a bounded time and stay within the tolerance
// that the copy documents, discretized too (without VTK's table build, 21 s for the close
// colours here); the CIEDE2000 cases VTK cannot evaluate safely are refused by name
// (Testing/Fuzz/README.md, finding 22). A sampled copy keeps its source's control points
// as its breaks, and pre-integration cuts pieces only there, not at every sample.
#include "CurvilinearTestUtilities.h"
#include "vtkCurvilinearPreintegration.h"
#include "vtkCurvilinearTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

using namespace vtkCurvilinear;

namespace
{
using curvilinear_test::Expect;

/// Largest difference, over 65 evenly spaced scalars, between the copy and VTK's table.
double DifferenceFromVTK(vtkColorTransferFunction* color, const TransferFunction& copy)
{
  constexpr int Values = 65;
  double table[3 * Values];
  double range[2];
  color->GetRange(range);
  color->GetTable(range[0], range[1], Values, table);
  double largest = 0.0;
  for (int n = 0; n < Values; ++n)
  {
    const double s = range[0] + (range[1] - range[0]) * n / (Values - 1);
    const auto rgb = copy.Color.Evaluate(s);
    for (int c = 0; c < 3; ++c)
    {
      largest = std::max(largest, std::fabs(rgb[c] - table[3 * n + c]));
    }
  }
  return largest;
}

/// Counts VTK's builds of its lookup table, the step that takes 21 s for the close colours.
class CountingDiscretizableFunction : public vtkDiscretizableColorTransferFunction
{
public:
  static CountingDiscretizableFunction* New();
  vtkTypeMacro(CountingDiscretizableFunction, vtkDiscretizableColorTransferFunction);
  void Build() override
  {
    ++this->Builds;
    this->Superclass::Build();
  }
  int Builds = 0;
};
vtkStandardNewMacro(CountingDiscretizableFunction);

/// Largest difference between the copy and VTK's GetColor at the copy's 4096 sample
/// scalars, where a discretized map is taken (between them the copy is linear).
double DifferenceFromDiscretized(
  vtkDiscretizableColorTransferFunction* color, const TransferFunction& copy)
{
  constexpr int Samples = 4096;
  double range[2];
  color->GetRange(range);
  double largest = 0.0;
  for (int n = 0; n < Samples; ++n)
  {
    const double s = range[0] + (range[1] - range[0]) * n / (Samples - 1);
    double rgb[3];
    color->GetColor(s, rgb);
    const auto ours = copy.Color.Evaluate(s);
    for (int c = 0; c < 3; ++c)
    {
      largest = std::max(largest, std::fabs(ours[c] - rgb[c]));
    }
  }
  return largest;
}

bool TestColorSpaces()
{
  bool ok = true;
  const char* names[] = { "RGB", "HSV", "Lab", "diverging", "CIEDE2000", "step" };
  for (int space = VTK_CTF_RGB; space <= VTK_CTF_STEP; ++space)
  {
    vtkNew<vtkColorTransferFunction> color;
    color->SetColorSpace(space);
    color->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
    color->AddRGBPoint(0.4, 0.9, 0.9, 0.1, 0.3, 0.5);
    color->AddRGBPoint(1.0, 0.8, 0.1, 0.1);
    TransferFunction copy;
    const std::string error = copy.SetColor(color);
    const double difference = error.empty() ? DifferenceFromVTK(color, copy) : HUGE_VAL;
    std::cout << names[space] << ": largest difference from VTK's table " << difference << "\n";
    // 4096 samples over the range, interpolated linearly: 1e-3 of a curved colour path
    // (and a step lands between two of VTK's scalars, where both agree). VTK's CIEDE2000
    // path moves in small jumps between the colours of its sampled grid, which linear
    // interpolation between two samples smooths by less than one 8-bit level.
    const double tolerance = space == VTK_CTF_LAB_CIEDE2000 ? 1.0 / 255.0 : 2e-3;
    ok &=
      Expect(error.empty() && difference < tolerance, std::string(names[space]) + " follows VTK");
    const std::vector<double> controlPoints = { 0.0, 0.4, 1.0 };
    ok &= Expect(copy.Color.Breaks() == controlPoints,
      std::string(names[space]) + ": the breaks are the control points");
  }
  return ok;
}

/// Pre-integration of a sampled colour map and a sharpness-edited opacity: the segments
/// that pieces are judged smooth in lie between the control points, not the 4096 samples.
bool TestBreaks()
{
  vtkNew<vtkColorTransferFunction> color;
  color->SetColorSpace(VTK_CTF_DIVERGING);
  color->AddRGBPoint(0.0, 0.23, 0.3, 0.75);
  color->AddRGBPoint(0.5, 0.87, 0.87, 0.87);
  color->AddRGBPoint(1.0, 0.7, 0.02, 0.15);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.3, 0.5, 0.5, 0.8);
  opacity->AddPoint(1.0, 0.1);
  TransferFunction transfer;
  bool ok = Expect(transfer.SetColor(color).empty() && transfer.SetOpacity(opacity).empty(),
    "a diverging colour map and an edited opacity are accepted");
  ok &= Expect(
    transfer.Color.NodePositions().size() > 1000 && transfer.Opacity.NodePositions().size() > 1000,
    "both are sampled");
  Preintegration table;
  table.Build(transfer, 1.0);
  // Breaks 0, 0.3, 0.5, 1: segments 0, 1, 2 between them.
  const double scalars[] = { 0.1, 0.29, 0.31, 0.49, 0.51, 0.99 };
  const int segments[] = { 0, 0, 1, 1, 2, 2 };
  for (int n = 0; n < 6; ++n)
  {
    const int segment = table.At(scalars[n]).Segment;
    ok &= Expect(segment == segments[n],
      "scalar " + std::to_string(scalars[n]) + " is in segment " + std::to_string(segment) +
        ", expected " + std::to_string(segments[n]));
  }
  // Adjacent segments meet at one break; segments 0 and 2 have 0.3 and 0.5 between them.
  const double middle = table.BreakPosition(Preintegration::MiddleBreak(0, 2));
  ok &= Expect(table.BreakPosition(Preintegration::MiddleBreak(0, 1)) == 0.3 &&
      table.BreakPosition(Preintegration::MiddleBreak(1, 2)) == 0.5 &&
      (middle == 0.3 || middle == 0.5),
    "the middle break between segments");
  return ok;
}

bool TestCIEDE2000()
{
  bool ok = true;
  // Neighbouring colours 0.02 apart: VTK would take minutes for a full table of them.
  vtkNew<vtkColorTransferFunction> close;
  close->SetColorSpace(VTK_CTF_LAB_CIEDE2000);
  close->AddRGBPoint(0.0, 0.50, 0.50, 0.50);
  close->AddRGBPoint(1.0, 0.52, 0.50, 0.50);
  close->AddRGBPoint(2.0, 0.52, 0.50, 0.50);
  close->AddRGBPoint(3.0, 0.10, 0.80, 0.30);
  TransferFunction copy;
  ok &= Expect(copy.SetColor(close).empty(), "close CIEDE2000 colours are accepted");
  const double difference = DifferenceFromVTK(close, copy);
  std::cout << "CIEDE2000 with close colours: largest difference from VTK's table " << difference
            << "\n";
  ok &= Expect(difference < 0.05, "close CIEDE2000 colours stay within 0.05 of VTK's");

  // Discretized: VTK's table of 8-bit colours, rebuilt from the copy's CIEDE2000 path (VTK
  // builds it with GetTable, 21 s for the close colours below). Against VTK's own
  // on colours far apart: the path within 1/255, so the 8-bit entries within 2/255.
  for (const int values : { 1, 7, 256 })
  {
    vtkNew<vtkDiscretizableColorTransferFunction> discrete;
    discrete->SetColorSpace(VTK_CTF_LAB_CIEDE2000);
    discrete->AddRGBPoint(-1.0, 0.1, 0.2, 0.9);
    discrete->AddRGBPoint(0.5, 0.9, 0.9, 0.1);
    discrete->AddRGBPoint(2.0, 0.8, 0.1, 0.1);
    discrete->DiscretizeOn();
    discrete->SetNumberOfValues(values);
    TransferFunction discreteCopy;
    const std::string error = discreteCopy.SetColor(discrete);
    const double discreteDifference =
      error.empty() ? DifferenceFromDiscretized(discrete, discreteCopy) : HUGE_VAL;
    std::cout << "CIEDE2000 discretized to " << values << " values: largest difference from VTK's "
              << discreteDifference << " " << error << "\n";
    ok &= Expect(discreteDifference <= 2.0 / 255.0 + 1e-12,
      "a discretized CIEDE2000 function follows VTK's lookup table");
  }
  // The close colours discretized: accepted at once. Entry n of the 256 is the path's
  // colour at 3 n / 255, which lies in the entry's own bin (3 n / 256 to 3 (n + 1) / 256),
  // so at any scalar the discretized colour differs from the path by no more than the
  // path moves within one bin width, plus 8-bit rounding.
  vtkNew<CountingDiscretizableFunction> closeDiscrete;
  closeDiscrete->DeepCopy(close);
  closeDiscrete->DiscretizeOn();
  closeDiscrete->SetNumberOfValues(256);
  TransferFunction closeDiscreteCopy;
  ok &= Expect(closeDiscreteCopy.SetColor(closeDiscrete).empty() && closeDiscrete->Builds == 0,
    "close discretized CIEDE2000 colours are accepted without VTK's table build");
  const double bin = 3.0 / 256.0;
  int outside = 0;
  for (int n = 0; n <= 300; ++n)
  {
    const double scalar = 3.0 * n / 300;
    const auto discretized = closeDiscreteCopy.Color.Evaluate(scalar);
    const auto path = copy.Color.Evaluate(scalar);
    double moves[3] = { 0.0, 0.0, 0.0 };
    for (int m = -64; m <= 64; ++m)
    {
      const auto near = copy.Color.Evaluate(scalar + bin * m / 64);
      for (int c = 0; c < 3; ++c)
      {
        moves[c] = std::max(moves[c], std::fabs(near[c] - path[c]));
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      outside += std::fabs(discretized[c] - path[c]) > moves[c] + 0.5 / 255.0 + 1e-6;
    }
  }
  std::cout << "CIEDE2000 discretized with close colours: " << outside
            << " of 903 values farther from the path than it moves within a bin\n";
  ok &= Expect(outside == 0, "close discretized CIEDE2000 colours follow the path");

  // VTK's build of a negative count ends the process; an empty table has colours in no node.
  for (const int values : { 0, -5 })
  {
    vtkNew<vtkDiscretizableColorTransferFunction> empty;
    empty->AddRGBPoint(0.0, 1.0, 0.0, 0.0);
    empty->AddRGBPoint(1.0, 0.0, 0.0, 1.0);
    empty->DiscretizeOn();
    empty->SetNumberOfValues(values);
    const std::string error = copy.SetColor(empty);
    std::cout << values << " values: " << error << "\n";
    ok &= Expect(error.find("NumberOfValues " + std::to_string(values)) != std::string::npos,
      "a discretized map with fewer than one value is refused by name");
  }

  vtkNew<vtkColorTransferFunction> outOfRange;
  outOfRange->SetColorSpace(VTK_CTF_LAB_CIEDE2000);
  outOfRange->AddRGBPoint(0.0, 0.5, 0.5, 0.5);
  outOfRange->AddRGBPoint(1.0, 1.5, 1.5, 1.5);
  const std::string rangeError = copy.SetColor(outOfRange);
  std::cout << "out of range: " << rangeError << "\n";
  ok &= Expect(rangeError.find("node 1 is (1, 1.5, 1.5, 1.5)") != std::string::npos &&
      rangeError.find("CIEDE2000") != std::string::npos,
    "an out-of-range CIEDE2000 colour is refused by node (VTK crashes on it)");

  vtkNew<vtkColorTransferFunction> logarithmic;
  logarithmic->SetColorSpace(VTK_CTF_LAB_CIEDE2000);
  logarithmic->SetScale(VTK_CTF_LOG10);
  logarithmic->AddRGBPoint(1.0, 0.1, 0.2, 0.9);
  logarithmic->AddRGBPoint(10.0, 0.9, 0.2, 0.1);
  const std::string scaleError = copy.SetColor(logarithmic);
  std::cout << "logarithmic: " << scaleError << "\n";
  ok &= Expect(scaleError.find("logarithmic") != std::string::npos,
    "a logarithmic CIEDE2000 function is refused, naming the scale");
  vtkNew<vtkDiscretizableColorTransferFunction> logarithmicDiscrete;
  logarithmicDiscrete->DeepCopy(logarithmic);
  logarithmicDiscrete->SetUseLogScale(1);
  logarithmicDiscrete->DiscretizeOn();
  ok &= Expect(copy.SetColor(logarithmicDiscrete) == scaleError,
    "a logarithmic CIEDE2000 function is refused discretized too");
  return ok;
}
} // namespace

int TestCurvilinearTransferFunction(int, char*[])
{
  bool ok = TestColorSpaces();
  ok &= TestCIEDE2000();
  ok &= TestBreaks();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
