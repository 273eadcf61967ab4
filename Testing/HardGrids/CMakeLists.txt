# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Hard-grid robustness tests: each case generates its grid (.vts) and scenes in the build
# tree at test time, renders them with cvrender (1 and 2 threads) and compares the image
# with the exact one from exact.py and with cvreference's. See each script's docstring.
curvilinear_add_python_test(HardGrids.OGridSeamExact test_oseam.py exact)
curvilinear_add_python_test(HardGrids.OGridSeamRounded test_oseam.py rounded)
curvilinear_add_python_test(HardGrids.CollapsedPole test_pole.py)
curvilinear_add_python_test(HardGrids.FoldedCells test_folded.py)
curvilinear_add_python_test(HardGrids.BoundaryLayer test_boundary_layer.py)
curvilinear_add_python_test(HardGrids.TwistedCells test_twisted.py)
curvilinear_add_python_test(HardGrids.OneCellThickFlat test_thin.py flat)
curvilinear_add_python_test(HardGrids.OneCellThickBent test_thin.py bent)
curvilinear_add_python_test(HardGrids.CameraInside test_camera_inside.py)
curvilinear_add_python_test(HardGrids.GrazingRays test_grazing.py)
curvilinear_add_python_test(HardGrids.RaysThroughGridPoints test_grid_points.py)
curvilinear_add_python_test(HardGrids.FarOriginFloat test_far_origin.py float)
curvilinear_add_python_test(HardGrids.FarOriginDouble test_far_origin.py double)
curvilinear_add_python_test(HardGrids.CellData test_attributes.py cell)
curvilinear_add_python_test(HardGrids.HiddenCells test_attributes.py hidden_cells)
curvilinear_add_python_test(HardGrids.HiddenPoints test_attributes.py hidden_points)
curvilinear_add_python_test(HardGrids.NaNPoints test_attributes.py nan_points)
curvilinear_add_python_test(HardGrids.NaNCells test_attributes.py nan_cells)
curvilinear_add_python_test(HardGrids.NonConvex test_nonconvex.py)
curvilinear_add_python_test(HardGrids.RandomScenes test_random.py 0 8)
curvilinear_add_python_test(HardGrids.Bluntfin test_real_data.py bluntfin)
curvilinear_add_python_test(HardGrids.Combustor test_real_data.py combustor)

# A case renders a few scenes with cvrender and cvreference: ten minutes each at most.
get_property(hardgrids_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${hardgrids_tests} PROPERTIES TIMEOUT 600)
# The cases fixed steps get wrong, at the renderer's default settings (test_integration.py).
foreach (variant thin_layer cell_jumps holes_dense narrow_peak tf_step saturation opaque)
  curvilinear_add_python_test(HardGrids.Integration.${variant} test_integration.py ${variant})
endforeach ()
