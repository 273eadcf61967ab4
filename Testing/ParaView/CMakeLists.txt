# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Tests of the "Curvilinear Volume" ParaView representation: pvpython (serial), pvbatch on
# 1 and 2 MPI ranks, pvserver on 2 ranks with a client, and the paraview GUI. They need a
# display (scripts/run-tests.sh runs ctest under Xvfb) and skip (exit 125) without one.
find_program(CURVILINEAR_PVPYTHON pvpython)
find_program(CURVILINEAR_PVBATCH pvbatch)
find_program(CURVILINEAR_PARAVIEW paraview)
find_program(CURVILINEAR_PVSERVER pvserver)
find_program(CURVILINEAR_MPIEXEC NAMES mpiexec mpirun)
if (NOT CURVILINEAR_PVPYTHON OR NOT CURVILINEAR_PVBATCH)
  message(STATUS "pvpython or pvbatch not found: no ParaView tests")
  return ()
endif ()

# Preloaded into the pvbatch ranks: ParaView's data movement between ranks parses VTK XML,
# which Debian's libexpat breaks without it (expat_reparse_shim.c).
find_package(EXPAT REQUIRED)
add_library(CurvilinearExpatShim MODULE expat_reparse_shim.c)
target_link_libraries(CurvilinearExpatShim PRIVATE EXPAT::EXPAT ${CMAKE_DL_LIBS})

# The tests of this folder find the plugin and the ParaView programs too.
list(APPEND curvilinear_test_env
  "CURVILINEAR_PLUGIN=$<TARGET_FILE:CurvilinearVolumePlugin>"
  "CURVILINEAR_EXPAT_SHIM=$<TARGET_FILE:CurvilinearExpatShim>"
  "PVPYTHON=${CURVILINEAR_PVPYTHON}"
  "PVBATCH=${CURVILINEAR_PVBATCH}"
  "PARAVIEW=${CURVILINEAR_PARAVIEW}"
  "PVSERVER=${CURVILINEAR_PVSERVER}"
  "MPIEXEC=${CURVILINEAR_MPIEXEC}")

# pvpython: the image against the command-line renderer's and the baseline.
curvilinear_add_python_test(ParaView.Serial.Terrain test_paraview.py serial terrain extents)
curvilinear_add_python_test(ParaView.Serial.TerrainShaded
  test_paraview.py serial terrain extents --shade)
curvilinear_add_python_test(ParaView.Serial.Bluntfin test_paraview.py serial bluntfin reader)
curvilinear_add_python_test(ParaView.Serial.Combustor test_paraview.py serial combustor reader)

# pvbatch on 2 ranks against 1 rank: a grid split into extents, slabs whose rank bounds
# overlap and alternate along the rays, and surfaces in the same view.
if (CURVILINEAR_MPIEXEC)
  curvilinear_add_python_test(ParaView.MPI.TerrainExtents
    test_paraview.py mpi terrain extents PROCESSORS 2)
  curvilinear_add_python_test(ParaView.MPI.TerrainInterleavedSurfaces
    test_paraview.py mpi terrain interleaved:4 --surfaces PROCESSORS 2)
  curvilinear_add_python_test(ParaView.MPI.BluntfinContiguous
    test_paraview.py mpi bluntfin contiguous:2 PROCESSORS 2)
  curvilinear_add_python_test(ParaView.MPI.CombustorInterleaved
    test_paraview.py mpi combustor interleaved:6 PROCESSORS 2)
endif ()

# The paraview GUI: the plugin from PV_PLUGIN_PATH, the representation chosen as in the
# menu, the screenshot compared.
if (CURVILINEAR_PARAVIEW)
  curvilinear_add_python_test(ParaView.GUI.Screenshot test_paraview_gui.py)
endif ()

# pvserver on 2 ranks with pvpython as its client.
if (CURVILINEAR_MPIEXEC AND CURVILINEAR_PVSERVER)
  curvilinear_add_python_test(ParaView.Server.TerrainInterleaved
    test_paraview.py server terrain interleaved:4 PROCESSORS 2)
endif ()

# Twenty minutes for each (a 2-rank pvbatch or pvserver run starts several ParaView
# processes, and each case renders more than once).
get_property(paraview_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${paraview_tests} PROPERTIES TIMEOUT 1200)
