// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The vtkVolume's matrix is honoured. The shaded example plume is rendered through a
// vtkVolume that is rotated, translated and scaled, and compared with the same grid
// transformed beforehand (vtkTransformFilter) and rendered through an identity vtkVolume,
// with the same camera and a headlight plus a scene light (so that lights must be taken
// into the grid's coordinates too). Uniform scale exercises the fast path (camera and
// lights into grid coordinates, unit distance rescaled), non-uniform scale the fallback
// (a world-space copy of the grid). Both must agree within 2/255 per channel.
#include "CurvilinearMapperTestUtilities.h"

#include "vtkLight.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"

namespace
{
/// The moved volume, the pre-transformed grid and the untransformed grid, each in its own
/// window. They live for the whole test: closing the only window of an X server that
/// resets when its last client leaves (Xvfb's default) can make the next one fail to open.
struct Views
{
  mapper_test::View Moved, Fixed, Untransformed;
};

bool CompareWithPretransformed(Views& views, vtkCurvilinearScene* scene, vtkStructuredGrid* grid,
  const double scale[3], const char* label, bool first)
{
  using namespace mapper_test;
  View& moved = views.Moved;
  View& fixed = views.Fixed;
  View& untransformed = views.Untransformed;
  if (first)
  {
    moved.Setup(scene, grid);
  }
  const double* bounds = grid->GetBounds();
  moved.Volume->SetOrigin(
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
  moved.Volume->SetOrientation(12.0, 28.0, -17.0);
  moved.Volume->SetPosition(900.0, -400.0, 250.0);
  moved.Volume->SetScale(scale[0], scale[1], scale[2]);

  vtkNew<vtkTransform> transform;
  transform->SetMatrix(moved.Volume->GetMatrix());
  vtkNew<vtkTransformFilter> filter;
  filter->SetInputData(grid);
  filter->SetTransform(transform);
  filter->Update();
  vtkStructuredGrid* transformed = vtkStructuredGrid::SafeDownCast(filter->GetOutput());
  if (!transformed)
  {
    std::cerr << "vtkTransformFilter did not produce a structured grid\n";
    return false;
  }
  if (first)
  {
    fixed.Setup(scene, transformed);
    untransformed.Setup(scene, grid); // what a mapper ignoring the matrix would show
  }
  fixed.Mapper->SetInputData(transformed);

  // Same camera framing the moved volume, same lights.
  CopyCamera(scene->GetCamera(), moved.Renderer->GetActiveCamera());
  moved.Renderer->ResetCamera();
  moved.Renderer->GetActiveCamera()->Azimuth(-35.0);
  moved.Renderer->GetActiveCamera()->Elevation(25.0);
  moved.Renderer->GetActiveCamera()->Dolly(1.3);
  moved.Renderer->ResetCameraClippingRange();
  fixed.Renderer->GetActiveCamera()->DeepCopy(moved.Renderer->GetActiveCamera());
  untransformed.Renderer->GetActiveCamera()->DeepCopy(moved.Renderer->GetActiveCamera());
  for (View* view : { &moved, &fixed, &untransformed })
  {
    if (!first)
    {
      view->Window->Render();
      continue;
    }
    vtkNew<vtkLight> headlight;
    headlight->SetLightTypeToHeadlight();
    headlight->SetIntensity(0.6);
    vtkNew<vtkLight> sun;
    sun->SetLightTypeToSceneLight();
    sun->SetPosition(-4000.0, 9000.0, 7000.0);
    sun->SetFocalPoint(3300.0, 2300.0, 0.0);
    sun->SetColor(1.0, 0.85, 0.7);
    sun->SetIntensity(0.7);
    view->Renderer->AddLight(headlight);
    view->Renderer->AddLight(sun);
    view->Window->Render();
  }
  const std::vector<float> a = ReadWindow(moved.Window);
  const std::vector<float> b = ReadWindow(fixed.Window);
  const std::vector<float> c = ReadWindow(untransformed.Window);

  long long covered = 0;
  const double* background = scene->GetBackground();
  for (std::size_t p = 0; p < b.size() / 3; ++p)
  {
    double e = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      e = std::max(e, std::fabs(b[3 * p + c] - background[c]));
    }
    covered += e > 10.0 / 255.0 ? 1 : 0;
  }
  const Difference d = Compare(a, b, 2.0 / 255.0);
  const Difference ignored = Compare(c, b, 2.0 / 255.0);
  std::printf("%s (%lld pixels show the plume):\n", label, covered);
  Print("  moved volume vs pre-transformed grid", d);
  Print("  untransformed volume vs pre-transformed grid (must differ)", ignored);
  if (covered < 5000)
  {
    std::cerr << label << ": the plume is not in view\n";
    return false;
  }
  if (ignored.Over < 2000)
  {
    std::cerr << label << ": the transformation changes too little for a meaningful test\n";
    return false;
  }
  if (d.Over > 0)
  {
    std::cerr << label << ": the moved volume does not render like the transformed grid\n";
    return false;
  }
  return true;
}
} // namespace

int TestCurvilinearVolumeMapperTransform(int argc, char* argv[])
{
  using namespace mapper_test;
  vtkSmartPointer<vtkCurvilinearScene> scene = LoadScene(argc, argv);
  if (!scene)
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkStructuredGrid> grid = MakePlume();
  const double uniform[3] = { 1.5, 1.5, 1.5 }, nonUniform[3] = { 1.0, 1.4, 2.5 };
  Views views;
  const bool similarity =
    CompareWithPretransformed(views, scene, grid, uniform, "rotation, uniform scale", true);
  const bool general =
    CompareWithPretransformed(views, scene, grid, nonUniform, "non-uniform scale", false);
  return similarity && general ? EXIT_SUCCESS : EXIT_FAILURE;
}
