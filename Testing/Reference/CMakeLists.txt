# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Independent brute-force reference renderer (see README in this folder) and its tests.
# cvreference uses the project's scene and image IO only, never Filters/RayCast.
add_executable(cvreference
  cvreference.cxx
  ReferenceCellLocator.cxx
  ReferenceField.cxx
  ReferenceRays.cxx
  ReferenceTrilinearCell.cxx)
target_link_libraries(cvreference PRIVATE
  CurvilinearVolume::IO
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::RenderingCore)

# The scripts live here and import reftest.py from here (and cvtest.py from ../Python).
curvilinear_add_python_test(Reference.Analytic test_reference_analytic.py)
curvilinear_add_python_test(Reference.CommandLine test_reference_cli.py)
curvilinear_add_python_test(Reference.VersusRenderer test_reference_versus_renderer.py
  TIMEOUT 1800)
