// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Intermixing with opaque geometry. An opaque vertical wall at x = 3300 m cuts through the
// plume of the example scene: the western half of the plume is in front of it, the
// eastern half hidden behind it, and part of the wall (south of the plume) stands in
// front of plume it hides. Checked numerically against the caster's own images, with the
// ray ends computed analytically (ray-plane intersection, independent of the mapper's
// depth-buffer conversion), for a parallel and for the scene's perspective projection;
// then the perspective image against a baseline (vtkRegressionTestImage and the stricter
// StrictBaselineCheck):
// - where the wall is in front of all the volume, the window shows the wall's colour
//   (from a render of the wall alone) unchanged, within 2/255;
// - where the volume is partly in front of the wall, the window shows the caster's image
//   ended at the wall, composited over the wall's colour, within 2/255 (and that differs
//   clearly from compositing the whole ray, which a mapper ignoring depth would show);
// - elsewhere the window shows the volume over the background, within 2/255.
#include "CurvilinearMapperTestUtilities.h"

#include "vtkActor.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindowInteractor.h"

namespace
{
constexpr double WallX = 3300.0;
constexpr double WallY[2] = { 300.0, 4300.0 };
constexpr double WallZ[2] = { -100.0, 1600.0 };

/// Distance along the ray of pixel (i, j) (row 0 at the bottom) to the wall, or a
/// negative value if the ray misses it. Rays as in Docs/scene-format.md.
double WallDistance(vtkCamera* camera, int i, int j, int width, int height)
{
  double d[3], u[3], r[3];
  const double* p = camera->GetPosition();
  const double* f = camera->GetFocalPoint();
  for (int a = 0; a < 3; ++a)
  {
    d[a] = f[a] - p[a];
    u[a] = camera->GetViewUp()[a];
  }
  vtkMath::Normalize(d);
  const double du = vtkMath::Dot(d, u);
  for (int a = 0; a < 3; ++a)
  {
    u[a] -= du * d[a];
  }
  vtkMath::Normalize(u);
  vtkMath::Cross(d, u, r);
  const bool parallel = camera->GetParallelProjection() != 0;
  const double t = parallel ? camera->GetParallelScale()
                            : std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0);
  const double aspect = static_cast<double>(width) / height;
  const double x = 2.0 * (i + 0.5) / width - 1.0, y = 2.0 * (j + 0.5) / height - 1.0;
  double origin[3], dir[3];
  for (int a = 0; a < 3; ++a)
  {
    if (parallel)
    {
      origin[a] = p[a] + x * t * aspect * r[a] + y * t * u[a];
      dir[a] = d[a];
    }
    else
    {
      origin[a] = p[a];
      dir[a] = d[a] + x * t * aspect * r[a] + y * t * u[a];
    }
  }
  vtkMath::Normalize(dir);
  if (std::fabs(dir[0]) < 1e-12)
  {
    return -1.0;
  }
  const double s = (WallX - origin[0]) / dir[0];
  const double hy = origin[1] + s * dir[1], hz = origin[2] + s * dir[2];
  if (s <= 0.0 || hy < WallY[0] || hy > WallY[1] || hz < WallZ[0] || hz > WallZ[1])
  {
    return -1.0;
  }
  return s;
}

/// Renders the wall alone and the wall with the volume, and checks the composition.
bool CheckComposition(
  mapper_test::View& view, vtkCurvilinearScene* scene, vtkStructuredGrid* grid, const char* label)
{
  using namespace mapper_test;
  vtkCamera* camera = view.Renderer->GetActiveCamera();
  std::printf("%s:\n", label);

  // The wall alone, then wall and volume, with the same clipping range.
  view.Volume->VisibilityOff();
  view.Window->Render();
  const std::vector<float> wallOnly = ReadWindow(view.Window);
  view.Volume->VisibilityOn();
  view.Window->Render();
  const std::vector<float> window = ReadWindow(view.Window);

  // The caster's own images: whole rays, and rays ended at the wall.
  const int n = WindowSize * WindowSize;
  std::vector<double> wallT(n);
  vtkNew<vtkFloatArray> ends;
  ends->SetNumberOfValues(n);
  for (int j = 0; j < WindowSize; ++j)
  {
    for (int i = 0; i < WindowSize; ++i)
    {
      wallT[j * WindowSize + i] = WallDistance(camera, i, j, WindowSize, WindowSize);
      ends->SetValue(j * WindowSize + i,
        wallT[j * WindowSize + i] > 0.0 ? static_cast<float>(wallT[j * WindowSize + i]) : 1e30f);
    }
  }
  vtkNew<vtkCurvilinearRayCaster> whole, ended;
  SetupCaster(whole, scene, grid, camera, WindowSize, WindowSize);
  SetupCaster(ended, scene, grid, camera, WindowSize, WindowSize);
  ended->SetRayEndDistances(ends);
  if (!whole->Render() || !ended->Render())
  {
    std::cerr << "caster: " << whole->GetErrorMessage() << ended->GetErrorMessage() << "\n";
    return false;
  }
  const float* a = whole->GetImage()->GetPointer(0);
  const float* b = ended->GetImage()->GetPointer(0);

  // Classify the pixels away from the wall's outline (all 3 x 3 neighbours agree).
  std::vector<char> occluded(n, 0), inFront(n, 0), free(n, 0);
  std::vector<float> expected(3 * static_cast<std::size_t>(n)),
    ignoringDepth(3 * static_cast<std::size_t>(n));
  const double* background = scene->GetBackground();
  for (int j = 1; j + 1 < WindowSize; ++j)
  {
    for (int i = 1; i + 1 < WindowSize; ++i)
    {
      const int p = j * WindowSize + i;
      int hits = 0;
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          hits += wallT[p + dj * WindowSize + di] > 0.0 ? 1 : 0;
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        const double under = hits ? wallOnly[3 * p + c] : background[c];
        expected[3 * p + c] = static_cast<float>(b[4 * p + c] + (1.0 - b[4 * p + 3]) * under);
        ignoringDepth[3 * p + c] = static_cast<float>(a[4 * p + c] + (1.0 - a[4 * p + 3]) * under);
      }
      if (hits == 9)
      {
        occluded[p] = b[4 * p + 3] < 0.002f && a[4 * p + 3] > 0.05f;
        inFront[p] = b[4 * p + 3] > 0.02f;
      }
      else if (hits == 0)
      {
        free[p] = 1;
      }
    }
  }
  long long occludedCount = 0, inFrontCount = 0, freeCount = 0, depthMatters = 0;
  for (int p = 0; p < n; ++p)
  {
    occludedCount += occluded[p];
    inFrontCount += inFront[p];
    freeCount += free[p];
    if (inFront[p])
    {
      double e = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        e = std::max(
          e, std::fabs(static_cast<double>(expected[3 * p + c]) - ignoringDepth[3 * p + c]));
      }
      depthMatters += e > 4.0 / 255.0 ? 1 : 0;
    }
  }
  std::printf("  pixels: %lld wall in front of the volume, %lld volume partly in front of the "
              "wall (%lld of them visibly different if depth were ignored), %lld off the wall\n",
    occludedCount, inFrontCount, depthMatters, freeCount);

  const double tolerance = 2.0 / 255.0;
  const Difference dOccluded = Compare(window, wallOnly, tolerance, &occluded);
  const Difference dInFront = Compare(window, expected, tolerance, &inFront);
  const Difference dIgnoring = Compare(window, ignoringDepth, tolerance, &inFront);
  const Difference dFree = Compare(window, expected, tolerance, &free);
  Print("  wall in front: window vs wall alone", dOccluded);
  Print("  volume in front: window vs caster ended at the wall, over the wall", dInFront);
  Print("  volume in front: window vs whole rays over the wall (must differ)", dIgnoring);
  Print("  off the wall: window vs caster over the background", dFree);

  bool ok = true;
  if (occludedCount < 1000 || inFrontCount < 1000 || depthMatters < 500)
  {
    std::cerr << label << ": the scene no longer exercises both cases\n";
    ok = false;
  }
  if (dOccluded.Over > 0 || dInFront.Over > 0 || dFree.Over > 0)
  {
    std::cerr << label << ": the window does not composite the volume with the wall correctly\n";
    ok = false;
  }

  return ok;
}
} // namespace

int TestCurvilinearVolumeMapperDepth(int argc, char* argv[])
{
  using namespace mapper_test;
  View view;
  if (!view.SetupExample(argc, argv))
  {
    return EXIT_FAILURE;
  }
  vtkCurvilinearScene* scene = view.Scene;
  vtkStructuredGrid* grid = view.Grid;

  vtkNew<vtkPlaneSource> wall;
  wall->SetOrigin(WallX, WallY[0], WallZ[0]);
  wall->SetPoint1(WallX, WallY[1], WallZ[0]);
  wall->SetPoint2(WallX, WallY[0], WallZ[1]);
  vtkNew<vtkPolyDataMapper> wallMapper;
  wallMapper->SetInputConnection(wall->GetOutputPort());
  vtkNew<vtkActor> wallActor;
  wallActor->SetMapper(wallMapper);
  wallActor->GetProperty()->SetColor(0.85, 0.8, 0.7);
  view.Renderer->AddActor(wallActor);
  vtkCamera* camera = view.Renderer->GetActiveCamera();
  view.Renderer->ResetCameraClippingRange();
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(view.Window);

  // Parallel projection first, then the scene's perspective camera (whose image is the
  // baseline).
  vtkNew<vtkCamera> perspective;
  perspective->DeepCopy(camera);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(2600.0);
  view.Renderer->ResetCameraClippingRange();
  bool ok = CheckComposition(view, scene, grid, "parallel projection");
  camera->DeepCopy(perspective);
  view.Renderer->ResetCameraClippingRange();
  ok = CheckComposition(view, scene, grid, "perspective projection") && ok;

  ok = StrictBaselineCheck(argc, argv, view.Window) && ok;
  const int result = vtkRegressionTestImage(view.Window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return ok && result != vtkRegressionTester::FAILED ? EXIT_SUCCESS : EXIT_FAILURE;
}
