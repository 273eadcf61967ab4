# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Image and numeric tests of vtkCurvilinearVolumeMapper. They need an OpenGL context
# (run under xvfb-run); baselines are plain PNG files in ../Data/Baseline.
set(scene_dir "${CMAKE_SOURCE_DIR}/Data")
set(TestCurvilinearVolumeMapper_ARGS --scene "${scene_dir}/terrain_plume.json")
set(TestCurvilinearVolumeMapperShaded_ARGS --scene "${scene_dir}/terrain_plume_shaded.json")
set(TestCurvilinearVolumeMapperDepth_ARGS --scene "${scene_dir}/terrain_plume.json")
set(TestCurvilinearVolumeMapperDirect_ARGS --scene "${scene_dir}/terrain_plume.json")
set(TestCurvilinearVolumeMapperInteractive_ARGS --scene "${scene_dir}/terrain_plume.json")
set(TestCurvilinearVolumeMapperTransform_ARGS --scene "${scene_dir}/terrain_plume_shaded.json")
set(TestCurvilinearVolumeMapperErrors_ARGS --scene "${scene_dir}/terrain_plume.json")
set(TestCurvilinearVolumeMapperProgress_ARGS --scene "${scene_dir}/terrain_plume.json")

vtk_add_test_cxx(vtkCurvilinearVolumeRenderingCxxTests tests
  NO_DATA
  TestCurvilinearVolumeMapper.cxx
  TestCurvilinearVolumeMapperShaded.cxx
  TestCurvilinearVolumeMapperDepth.cxx
  TestCurvilinearVolumeMapperDirect.cxx,NO_VALID
  TestCurvilinearVolumeMapperInteractive.cxx,NO_VALID
  TestCurvilinearVolumeMapperTransform.cxx,NO_VALID
  TestCurvilinearVolumeMapperErrors.cxx,NO_VALID
  TestCurvilinearVolumeMapperProgress.cxx,NO_VALID
  TestCurvilinearVersusFixedPoint.cxx,NO_VALID)
vtk_test_cxx_executable(vtkCurvilinearVolumeRenderingCxxTests tests
  RENDERING_FACTORY
  CurvilinearMapperTestUtilities.h
  TestCurvilinearVolumeMapperScene.h)
