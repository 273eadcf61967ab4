# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Integration tests: the command-line renderer on scene files, checked with numpy.
# Module unit and image tests live beside their modules (Filters/*/Testing).
# Script tests use curvilinear_add_python_test (CMake/CurvilinearTesting.cmake).
curvilinear_add_python_test(CLI.ExampleScene Python/test_example_scene.py)
curvilinear_add_python_test(CLI.ExamplePicture Python/test_example_picture.py)
curvilinear_add_python_test(Python.Wrapping Python/test_python_wrapping.py)
curvilinear_add_python_test(IO.VTSLayouts Python/test_vts_layouts.py)
curvilinear_add_python_test(IO.ReaderPipeline Python/test_reader_pipeline.py)

add_subdirectory(Reference)
add_subdirectory(HardGrids)
add_subdirectory(ParaView)
