# Hard-grid robustness tests: each case generates its grid (.vts) and scenes in the build
# tree at test time, renders them with cvrender (1 and 2 threads) and compares the image
# with the exact one from exact.py and with cvreference's. See each script's docstring.
function (hardgrids_add_test name script)
  add_test(NAME "HardGrids.${name}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${script}" ${ARGN})
  set_tests_properties("HardGrids.${name}" PROPERTIES
    ENVIRONMENT "${curvilinear_test_env}"
    SKIP_RETURN_CODE 125
    TIMEOUT 600)
endfunction ()

hardgrids_add_test(OGridSeamExact test_oseam.py exact)
hardgrids_add_test(OGridSeamRounded test_oseam.py rounded)
hardgrids_add_test(CollapsedPole test_pole.py)
hardgrids_add_test(FoldedCells test_folded.py)
hardgrids_add_test(BoundaryLayer test_boundary_layer.py)
hardgrids_add_test(TwistedCells test_twisted.py)
hardgrids_add_test(OneCellThickFlat test_thin.py flat)
hardgrids_add_test(OneCellThickBent test_thin.py bent)
hardgrids_add_test(CameraInside test_camera_inside.py)
hardgrids_add_test(GrazingRays test_grazing.py)
hardgrids_add_test(RaysThroughGridPoints test_grid_points.py)
hardgrids_add_test(FarOriginFloat test_far_origin.py float)
hardgrids_add_test(FarOriginDouble test_far_origin.py double)
hardgrids_add_test(CellData test_attributes.py cell)
hardgrids_add_test(HiddenCells test_attributes.py hidden_cells)
hardgrids_add_test(HiddenPoints test_attributes.py hidden_points)
hardgrids_add_test(NaNPoints test_attributes.py nan_points)
hardgrids_add_test(NaNCells test_attributes.py nan_cells)
hardgrids_add_test(NonConvex test_nonconvex.py)
hardgrids_add_test(RandomScenes test_random.py 0 8)
hardgrids_add_test(Bluntfin test_real_data.py bluntfin)
hardgrids_add_test(Combustor test_real_data.py combustor)
