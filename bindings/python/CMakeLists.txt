# The Python module `offroad` (pybind11 and NumPy from Debian), built into build/python:
#   PYTHONPATH=build/python /usr/bin/python3 -c 'import offroad'
# Debian's python3-pybind11 and python3-numpy belong to the system interpreter, /usr/bin/python3; a
# `python3` found first on PATH (pyenv, a virtualenv) may have neither, so that interpreter is the
# default when it exists and none was given (-DPython_EXECUTABLE=... chooses another).
option(OFFROAD_BUILD_PYTHON "Build the Python module offroad (bindings/python)" ON)
if(NOT OFFROAD_BUILD_PYTHON)
  return()
endif()

if(NOT Python_EXECUTABLE AND NOT Python3_EXECUTABLE AND NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
elseif(NOT Python_EXECUTABLE AND Python3_EXECUTABLE)
  set(Python_EXECUTABLE ${Python3_EXECUTABLE} CACHE FILEPATH "The Python interpreter the module is built for")
elseif(NOT Python_EXECUTABLE AND PYTHON_EXECUTABLE)
  set(Python_EXECUTABLE ${PYTHON_EXECUTABLE} CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)
execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
if(numpy_missing)
  message(FATAL_ERROR "offroad: ${Python_EXECUTABLE} has no numpy (Debian: python3-numpy); "
                      "give another interpreter with -DPython_EXECUTABLE=... or -DOFFROAD_BUILD_PYTHON=OFF")
endif()

# NO_EXTRAS: no link-time optimisation (the layers it links are ordinary static libraries, so it would
# only reach this file) and no stripping.
pybind11_add_module(offroad_python MODULE NO_EXTRAS offroad_module.cpp)
set_target_properties(offroad_python PROPERTIES
  OUTPUT_NAME offroad
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(offroad_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(offroad_python PRIVATE offroad_commands)

# For the tests (tests/CMakeLists.txt): the interpreter that imports the module.
set(OFFROAD_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")
