# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# CurvilinearVolume::InSitu: the Catalyst adaptor, the steering file and the C API.
set(classes
  vtkCurvilinearInSituAdaptor
  vtkCurvilinearSteeringFile)

vtk_module_add_module(CurvilinearVolume::InSitu
  CLASSES ${classes}
  SOURCES CurvilinearInSitu.cxx
  HEADERS CurvilinearInSitu.h)

# The plugin of this build, loaded into Catalyst unless CURVILINEAR_PLUGIN says otherwise
# (a run-time dependency only: the library does not link it).
if (TARGET CurvilinearVolumePlugin)
  vtk_module_definitions(CurvilinearVolume::InSitu
    PRIVATE "CURVILINEAR_INSITU_DEFAULT_PLUGIN=\"$<TARGET_FILE:CurvilinearVolumePlugin>\"")
endif ()

# The web view (InSitu/Web): its Catalyst script, its server and the Python that runs the
# server (trame; scripts/setup.sh makes the virtual environment .venv-web).
set(CURVILINEAR_WEB_PYTHON "${PROJECT_SOURCE_DIR}/.venv-web/bin/python" CACHE FILEPATH
  "Python with trame, for the web view's server")
vtk_module_definitions(CurvilinearVolume::InSitu
  PRIVATE
    "CURVILINEAR_INSITU_WEB_SCRIPT=\"${CMAKE_CURRENT_SOURCE_DIR}/../Web/web_view.py\""
    "CURVILINEAR_INSITU_WEB_SERVER=\"${CMAKE_CURRENT_SOURCE_DIR}/../Web/web_server.py\""
    "CURVILINEAR_INSITU_WEB_PYTHON=\"${CURVILINEAR_WEB_PYTHON}\"")
