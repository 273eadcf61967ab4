// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Image regression test of vtkCurvilinearVolumeMapper on the example scene, unshaded:
// the terrain plume with the camera and transfer functions of Data/terrain_plume.json,
// in a 400 x 400 window. The shaded twin is TestCurvilinearVolumeMapperShaded.
#include "CurvilinearMapperTestUtilities.h"
#include "TestCurvilinearVolumeMapperScene.h"

int TestCurvilinearVolumeMapper(int argc, char* argv[])
{
  return mapper_test::RunSceneRegression(argc, argv, false);
}
