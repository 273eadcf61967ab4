# Integration tests: the command-line renderer on scene files, checked with numpy.
# Module unit and image tests live beside their modules (Filters/*/Testing).
set(curvilinear_test_env
  "CVRENDER=$<TARGET_FILE:cvrender>"
  "CVEXAMPLE=$<TARGET_FILE:cvexample>"
  "CVREFERENCE=$<TARGET_FILE:cvreference>"
  "CURVILINEAR_BUILD=${CMAKE_BINARY_DIR}"
  "CURVILINEAR_SOURCE=${CMAKE_SOURCE_DIR}"
  "CURVILINEAR_SHARED_DATA=${CURVILINEAR_SHARED_DATA}"
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "PYTHONDONTWRITEBYTECODE=1")

function (curvilinear_add_python_test name script)
  add_test(NAME "${name}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/${script}" ${ARGN})
  set_tests_properties("${name}" PROPERTIES
    ENVIRONMENT "${curvilinear_test_env}"
    SKIP_RETURN_CODE 125)
endfunction ()

curvilinear_add_python_test(CLI.ExampleScene test_example_scene.py)
curvilinear_add_python_test(Python.Wrapping test_python_wrapping.py)
curvilinear_add_python_test(IO.VTSLayouts test_vts_layouts.py)

add_subdirectory(Reference)
add_subdirectory(HardGrids)
add_subdirectory(ParaView)
