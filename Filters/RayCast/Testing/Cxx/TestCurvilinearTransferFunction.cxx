// Unit tests of the copy of VTK's colour transfer functions into the caster's evaluator:
// in every colour space (with a midpoint and sharpness edit) the copy follows VTK's own
// table; CIEDE2000 functions with nearly equal neighbouring colours, on which VTK's path
// search takes 0.13 s per value, are copied in a bounded time and stay within the tolerance
// that the copy documents; the CIEDE2000 cases VTK cannot evaluate safely are refused by
// name (Testing/Fuzz/README.md, finding 22).
#include "CurvilinearTestUtilities.h"
#include "vtkCurvilinearTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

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
    ok &= Expect(error.empty() && difference < tolerance, std::string(names[space]) + " follows VTK");
  }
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
  return ok;
}
} // namespace

int TestCurvilinearTransferFunction(int, char*[])
{
  bool ok = TestColorSpaces();
  ok &= TestCIEDE2000();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
