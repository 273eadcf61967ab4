// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The mapper hands the caster's image to the window unchanged: for a volume-only render,
// the window's RGB must equal the caster's own image for the same camera and size,
// composited over the background, within 2/255 per channel (the framebuffer holds 8 bits
// per channel; the background itself is rounded to 8 bits). Checked for the 400 x 400
// window of the example scene, and for a renderer covering only part of a 400 x 300
// window (viewport origin, size and aspect ratio different from the window's).
#include "CurvilinearMapperTestUtilities.h"

namespace
{
bool CompareWithCaster(mapper_test::View& view, vtkCurvilinearScene* scene, vtkStructuredGrid* grid,
  int windowWidth, int windowHeight, const double viewport[4], const char* label)
{
  using namespace mapper_test;
  view.Setup(scene, grid);
  view.Window->SetSize(windowWidth, windowHeight);
  view.Renderer->SetViewport(const_cast<double*>(viewport));
  view.Window->Render();
  const std::vector<float> window = ReadWindow(view.Window);

  int width, height, x0, y0;
  view.Renderer->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  std::vector<float> inViewport(3 * static_cast<std::size_t>(width) * height);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        inViewport[3 * (static_cast<std::size_t>(j) * width + i) + c] =
          window[3 * (static_cast<std::size_t>(j + y0) * windowWidth + i + x0) + c];
      }
    }
  }

  vtkNew<vtkCurvilinearRayCaster> caster;
  SetupCaster(caster, scene, grid, view.Renderer->GetActiveCamera(), width, height);
  if (!caster->Render())
  {
    std::cerr << "caster: " << caster->GetErrorMessage() << "\n";
    return false;
  }
  const std::vector<float> expected = Composite(caster->GetImage(), scene->GetBackground());

  // The image must not be trivial, or the comparison proves nothing.
  long long covered = 0;
  const float* rgba = caster->GetImage()->GetPointer(0);
  for (int n = 0; n < width * height; ++n)
  {
    covered += rgba[4 * n + 3] > 0.05f ? 1 : 0;
  }
  const Difference d = Compare(inViewport, expected, 2.0 / 255.0);
  std::printf("%s: viewport %d x %d at (%d, %d), %lld pixels with alpha > 0.05\n  ", label, width,
    height, x0, y0, covered);
  Print("window vs caster over background", d);
  if (covered < width * height / 20)
  {
    std::cerr << label << ": the plume covers too little of the image for a meaningful test\n";
    return false;
  }
  if (d.Over > 0)
  {
    std::cerr << label << ": the window differs from the caster's image by more than 2/255\n";
    return false;
  }
  return true;
}
} // namespace

int TestCurvilinearVolumeMapperDirect(int argc, char* argv[])
{
  using namespace mapper_test;
  vtkSmartPointer<vtkCurvilinearScene> scene = LoadScene(argc, argv);
  if (!scene)
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkStructuredGrid> grid = MakePlume();
  // Both windows live until the end: closing the only window of an X server that resets
  // when its last client leaves (Xvfb's default) can make the next window fail to open.
  View first, second;
  const double full[4] = { 0.0, 0.0, 1.0, 1.0 }, part[4] = { 0.1, 0.2, 0.9, 0.7 };
  const bool whole =
    CompareWithCaster(first, scene, grid, WindowSize, WindowSize, full, "whole window");
  const bool viewport = CompareWithCaster(second, scene, grid, 400, 300, part, "part of a window");
  return whole && viewport ? EXIT_SUCCESS : EXIT_FAILURE;
}
