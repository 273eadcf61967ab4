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
function (curvilinear_add_reference_test name script)
  add_test(NAME "${name}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
  set_tests_properties("${name}" PROPERTIES
    ENVIRONMENT "${curvilinear_test_env}"
    SKIP_RETURN_CODE 125
    ${ARGN})
endfunction ()

curvilinear_add_reference_test(Reference.Analytic test_reference_analytic.py)
curvilinear_add_reference_test(Reference.CommandLine test_reference_cli.py)
curvilinear_add_reference_test(Reference.VersusRenderer test_reference_versus_renderer.py
  TIMEOUT 1800)
