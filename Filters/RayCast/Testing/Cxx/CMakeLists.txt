# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Unit tests of the ray-casting core. None needs a display; none has a baseline image:
# each compares with an analytic result or with another render of the same scene.
vtk_add_test_cxx(vtkCurvilinearVolumeRayCastCxxTests tests
  NO_VALID NO_OUTPUT NO_DATA
  TestCurvilinearBlocks.cxx
  TestCurvilinearBoundary.cxx
  TestCurvilinearCellWalk.cxx
  TestCurvilinearConsistency.cxx
  TestCurvilinearConvergence.cxx
  TestCurvilinearErrors.cxx
  TestCurvilinearLinearField.cxx
  TestCurvilinearPieceIntegrator.cxx
  TestCurvilinearPieceLocator.cxx
  TestCurvilinearProgress.cxx
  TestCurvilinearSlab.cxx
  TestCurvilinearTransferFunction.cxx)
vtk_test_cxx_executable(vtkCurvilinearVolumeRayCastCxxTests tests)
