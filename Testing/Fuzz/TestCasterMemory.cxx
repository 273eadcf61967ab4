// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Memory of vtkCurvilinearRayCaster against grid and image size (README.md, "Memory").
//
//   TestCasterMemory          checks, for grids and images of several sizes, that the
//                             caster's AccelerationBytes follows its formula and that the
//                             peak resident set of a first render stays within the bound
//                             below; prints the measurements
//   TestCasterMemory --table  the same measurements on larger sizes, printed only
//   TestCasterMemory --limits with the address space limited, an image and a grid whose
//                             structures do not fit must give an error from Render(), not
//                             a crash (skipped under sanitizers, which reserve terabytes of
//                             address space)
//
// Formula (B bricks of 4^3 cells, Q boundary quads, C cells, P pixels, T 16 x 16 tiles):
//   AccelerationBytes = 24 B + 8 B + 32 B x (2 B - 1) + 8 B per visible brick  (<= 104 B x B)
//                       + Q / 8 + C / 8 when blanked (+ 24 B per point, 8 B per value when
//                       points or scalars are neither float nor double)
//   render peak       <= AccelerationBytes + 16 B x P (the RGBA image) + per-frame tile bins
// The tile bins hold 20 B per (item, tile) pair of every boundary quad and visible brick
// box; from outside the grid that is about 20 B x (Q + B + depth x T); from inside, every
// item straddling the eye plane is binned to all T tiles (measured by --table).
#include "FuzzCommon.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkCurvilinearRayCaster.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include <malloc.h>
#include <sys/resource.h>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define CURVILINEAR_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define CURVILINEAR_SANITIZED 1
#endif
#endif

namespace
{
/// A curved n x n x n grid over [0, 1]^3 with point scalars "f" (float), or with integer
/// points and scalars (which the caster converts, keeping copies).
vtkSmartPointer<vtkStructuredGrid> MakeGrid(int n, bool integers = false)
{
  const double scale = integers ? 1000.0 : 1.0;
  const int type = integers ? VTK_INT : VTK_FLOAT;
  auto place = [scale](double u, double v, double w, double* x)
  {
    x[0] = scale * (u + 0.1 * std::sin(3.0 * v));
    x[1] = scale * v;
    x[2] = scale * (w + 0.05 * u);
    return scale * (0.5 + 0.5 * std::sin(6.0 * u + 4.0 * v * w));
  };
  return curvilinear_fuzz::MakeGridFrom(n, n, n, type, type, place);
}

long long StatusKiB(const std::string& key)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, key.size(), key) == 0)
    {
      return std::stoll(line.substr(key.size() + 1));
    }
  }
  return -1;
}

/// Resets the peak resident set (VmHWM) to the current one; false where not supported.
bool ResetPeak()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.close();
  return static_cast<bool>(clear);
}

struct Measurement
{
  long long AccelerationBytes = 0;
  long long PeakGrowth = 0; // bytes; -1 when the peak cannot be measured
  long long Formula = 0;    // 104 B per brick + 1 bit per boundary quad (float data)
  long long Pixels = 0;
  double Seconds = 0.0;
  bool Rendered = false;
};

Measurement Measure(int n, int width, int height, bool inside)
{
  auto grid = MakeGrid(n);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.3, 1.0);
  color->AddRGBPoint(1.0, 1.0, 0.4, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.3, 0.0);
  opacity->AddPoint(1.0, 0.6);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.1);
  vtkNew<vtkCamera> camera;
  if (inside)
  {
    camera->SetPosition(0.5, 0.45, 0.5);
    camera->SetFocalPoint(0.55, 1.0, 0.52);
    camera->SetViewAngle(90.0);
  }
  else
  {
    camera->SetPosition(2.2, -1.6, 1.9);
    camera->SetFocalPoint(0.5, 0.5, 0.5);
  }
  camera->SetViewUp(0.0, 0.0, 1.0);
  vtkNew<vtkCurvilinearRayCaster> caster;
  caster->SetInputData(grid);
  caster->SetVolumeProperty(property);
  caster->SetCamera(camera);
  caster->SetImageSize(width, height);

  malloc_trim(0);
  const long long before = StatusKiB("VmRSS:");
  const bool peakKnown = ResetPeak();
  Measurement m;
  m.Rendered = caster->Render();
  m.PeakGrowth = peakKnown ? 1024 * (StatusKiB("VmHWM:") - before) : -1;
  const auto& stats = caster->GetStatistics();
  m.AccelerationBytes = stats.AccelerationBytes;
  m.Seconds = stats.PrepareSeconds + stats.RenderSeconds;
  const long long cells = n - 1, bricks = (cells + 3) / 4;
  const long long quads = 6 * cells * cells;
  m.Formula = 104 * bricks * bricks * bricks + 8 * ((quads + 63) / 64);
  m.Pixels = static_cast<long long>(width) * height;
  return m;
}

void Print(const char* view, int n, int width, int height, const Measurement& m)
{
  std::printf("%-8s grid %4d^3  image %5d x %-5d  acceleration %10.2f MiB (formula <= %8.2f)"
              "  render peak +%9.2f MiB (image %8.2f MiB)  %7.2f s\n",
    view, n, width, height, m.AccelerationBytes / 1048576.0, m.Formula / 1048576.0,
    m.PeakGrowth / 1048576.0, 16.0 * m.Pixels / 1048576.0, m.Seconds);
}

/// The checked sizes: the formula holds exactly and the peak stays within its bound.
int Check(bool table)
{
  struct Case
  {
    int N, Width, Height;
    bool Inside;
  };
  const Case checked[] = { { 17, 256, 256, false }, { 33, 256, 256, false },
    { 65, 256, 256, false }, { 33, 64, 64, false }, { 33, 512, 512, false },
    { 33, 1024, 1024, false }, { 33, 256, 256, true } };
  const Case larger[] = { { 129, 256, 256, false }, { 193, 256, 256, false },
    { 33, 2048, 2048, false }, { 33, 4096, 4096, false }, { 129, 1024, 1024, false },
    { 65, 512, 512, true }, { 129, 512, 512, true }, { 129, 1024, 1024, true } };
  int failures = 0;
  for (const Case& c : checked)
  {
    const Measurement m = Measure(c.N, c.Width, c.Height, c.Inside);
    Print(c.Inside ? "inside" : "outside", c.N, c.Width, c.Height, m);
    // 32 B per brick at least (box and range) plus tree nodes: exact to within the
    // visible-brick list.
    const long long cells = c.N - 1, bricks = (cells + 3) / 4;
    const long long exactWithoutVisible = 64 * bricks * bricks * bricks - 32 +
      8 * ((6 * cells * cells + 63) / 64) + 32 * bricks * bricks * bricks;
    const bool formula =
      m.AccelerationBytes <= m.Formula && m.AccelerationBytes >= exactWithoutVisible;
    const long long bound = m.AccelerationBytes + 16 * m.Pixels +
      20 * (12 * cells * cells + 2 * bricks * bricks * bricks) + 64 * 1048576;
    const bool peak = m.PeakGrowth < 0 || m.PeakGrowth <= bound;
    if (!m.Rendered || !formula || !peak)
    {
      std::printf("  FAILED:%s%s%s\n", m.Rendered ? "" : " render failed;",
        formula ? "" : " acceleration bytes off the formula;", peak ? "" : " peak above the bound");
      ++failures;
    }
  }
  for (const Case& c : larger)
  {
    if (table)
    {
      Print(c.Inside ? "inside" : "outside", c.N, c.Width, c.Height,
        Measure(c.N, c.Width, c.Height, c.Inside));
    }
  }
  std::printf(
    "%d of %zu checked sizes out of bounds\n", failures, sizeof(checked) / sizeof(checked[0]));
  return failures == 0 ? 0 : 1;
}

/// Renders with only `limit` bytes of address space; an error is the expected outcome.
bool FailsCleanly(const char* what, vtkCurvilinearRayCaster* caster)
{
  const bool rendered = caster->Render();
  std::printf("%s: %s\n", what, rendered ? "rendered" : caster->GetErrorMessage().c_str());
  return !rendered && !caster->GetErrorMessage().empty();
}

int Limits()
{
#ifdef CURVILINEAR_SANITIZED
  std::printf("--limits is skipped under sanitizers (they reserve terabytes of address space)\n");
  return 0;
#else
  // Built before the limit: a grid of 32 M points with integer coordinates (384 MiB), which
  // the caster copies to doubles (768 MiB) before it renders.
  auto big = MakeGrid(318, true);
  const rlim_t limit = static_cast<rlim_t>(1536) << 20;
  rlimit address{ limit, limit };
  if (setrlimit(RLIMIT_AS, &address) != 0)
  {
    std::perror("setrlimit");
    return 1;
  }
  vtkNew<vtkCallbackCommand> quiet;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.2);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(2.2, -1.6, 1.9);
  camera->SetFocalPoint(0.5, 0.5, 0.5);
  bool ok = true;
  {
    auto small = MakeGrid(9);
    vtkNew<vtkCurvilinearRayCaster> caster;
    caster->AddObserver(vtkCommand::ErrorEvent, quiet);
    caster->SetInputData(small);
    caster->SetVolumeProperty(property);
    caster->SetCamera(camera);
    caster->SetImageSize(16384, 16384); // 4 GiB of RGBA
    ok = FailsCleanly("image 16384 x 16384 within 1.5 GiB", caster) && ok;
  }
  {
    vtkNew<vtkCurvilinearRayCaster> caster;
    caster->AddObserver(vtkCommand::ErrorEvent, quiet);
    caster->SetInputData(big);
    caster->SetVolumeProperty(property);
    caster->SetCamera(camera);
    caster->SetImageSize(64, 64);
    ok = FailsCleanly("integer grid 318^3 within 1.5 GiB", caster) && ok;
  }
  return ok ? 0 : 1;
#endif
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "--limits")
  {
    return Limits();
  }
  return Check(mode == "--table");
}
