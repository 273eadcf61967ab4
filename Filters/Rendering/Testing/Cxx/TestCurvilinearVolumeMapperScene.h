// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The body of TestCurvilinearVolumeMapper and TestCurvilinearVolumeMapperShaded: render
// the example scene once and compare the window with the baseline image. Test code only.
#ifndef TestCurvilinearVolumeMapperScene_h
#define TestCurvilinearVolumeMapperScene_h

#include "CurvilinearMapperTestUtilities.h"

#include "vtkRegressionTestImage.h"
#include "vtkRenderWindowInteractor.h"

namespace mapper_test
{
inline int RunSceneRegression(int argc, char* argv[], bool shaded)
{
  vtkSmartPointer<vtkCurvilinearScene> scene = LoadScene(argc, argv);
  if (!scene)
  {
    return EXIT_FAILURE;
  }
  if ((scene->GetVolumeProperty()->GetShade() != 0) != shaded)
  {
    std::cerr << "the scene file's shading does not match this test\n";
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkStructuredGrid> grid = MakePlume();
  View view;
  view.Setup(scene, grid);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(view.Window);
  view.Window->Render();
  std::printf("%s render: %.3f s for %d x %d rays\n", shaded ? "shaded" : "unshaded",
    view.Mapper->GetTimeToDraw(), view.Mapper->GetLastImageSize()[0],
    view.Mapper->GetLastImageSize()[1]);

  const bool strict = StrictBaselineCheck(argc, argv, view.Window);
  const int result = vtkRegressionTestImage(view.Window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return strict && result != vtkRegressionTester::FAILED ? EXIT_SUCCESS : EXIT_FAILURE;
}
} // namespace mapper_test

#endif
