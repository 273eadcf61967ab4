// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Image regression test of vtkCurvilinearVolumeMapper on the example scene, shaded with
// the renderer's headlight (Data/terrain_plume_shaded.json), in a 400 x 400 window.
#include "CurvilinearMapperTestUtilities.h"
#include "TestCurvilinearVolumeMapperScene.h"

int TestCurvilinearVolumeMapperShaded(int argc, char* argv[])
{
  return mapper_test::RunSceneRegression(argc, argv, true);
}
