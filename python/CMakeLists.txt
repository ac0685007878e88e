# python/ — the `sightline` Python package: a pybind11 module over the public API (include/sightline/)
# and the shared library, nothing else. Built into build/python/sightline/ (PYTHONPATH=build/python)
# and installed by `cmake --install` into the Python's site directory under the prefix.
if(NOT SIGHTLINE_PYTHON)
  return()
endif()
# A sanitized module cannot be loaded by an uninstrumented interpreter.
if(SIGHTLINE_SANITIZE OR SIGHTLINE_FUZZ)
  message(STATUS "Sightline Python module: off (not built with sanitizers)")
  return()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "Sightline Python module: off (Python 3 with its development files not found; "
                 "Debian: python3-dev, or set Python3_EXECUTABLE)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Sightline Python module: off (pybind11 not found for ${Python3_EXECUTABLE}; Debian: pybind11-dev)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
if(numpy_missing)
  message(STATUS "Sightline Python module: off (numpy not importable by ${Python3_EXECUTABLE}; Debian: python3-numpy)")
  return()
endif()
# For tests/python, a sibling directory that does not see this one's find_package results.
set(SIGHTLINE_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "The Python the sightline module is built for")
message(STATUS "Sightline Python module: on, for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")

set(SIGHTLINE_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/sightline)
# NO_EXTRAS: no LTO (GCC 12's LTO warns falsely about std::string copies; the module is a thin layer).
pybind11_add_module(sightline_python MODULE NO_EXTRAS
  arrays.cpp
  bind_bsp.cpp
  bind_camera.cpp
  bind_check.cpp
  bind_check_frame.cpp
  bind_renderer.cpp
  bind_scene.cpp
  bind_timing.cpp
  bind_visibility.cpp
  errors.cpp
  frame_arrays.cpp
  options.cpp
  sightline_module.cpp
  stats_dict.cpp)
# Only the installed interface: public headers and the shared library (not sightline_build_settings,
# whose include path would reach the engine's private headers).
target_link_libraries(sightline_python PRIVATE sightline::sightline)
target_compile_options(sightline_python PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
set_target_properties(sightline_python PROPERTIES
  OUTPUT_NAME _sightline
  LIBRARY_OUTPUT_DIRECTORY ${SIGHTLINE_PYTHON_PACKAGE_DIR})

# The pure-Python part of the package beside the module, so build/python is importable as is.
foreach(file __init__.py __init__.pyi py.typed)
  configure_file(sightline/${file} ${SIGHTLINE_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# Install: the interpreter's platlib, relative to the prefix (Debian: lib/python3.11/dist-packages,
# a venv: lib/python3.X/site-packages), and an RPATH from there to the installed libsightline.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c [=[
import os, sysconfig
parts = sysconfig.get_path("platlib").split(os.sep)
lib = max(i for i, p in enumerate(parts) if p in ("lib", "lib64"))
print("/".join(parts[lib:]), end="")
]=]
  OUTPUT_VARIABLE default_site RESULT_VARIABLE site_failed)
if(site_failed OR default_site STREQUAL "")
  set(default_site ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(SIGHTLINE_PYTHON_INSTALL_DIR ${default_site} CACHE STRING
    "Where cmake --install puts the sightline Python package, relative to the install prefix")
file(RELATIVE_PATH module_to_lib /prefix/${SIGHTLINE_PYTHON_INSTALL_DIR}/sightline /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(sightline_python PROPERTIES INSTALL_RPATH "$ORIGIN/${module_to_lib}")
install(TARGETS sightline_python LIBRARY DESTINATION ${SIGHTLINE_PYTHON_INSTALL_DIR}/sightline)
install(FILES sightline/__init__.py sightline/__init__.pyi sightline/py.typed
        DESTINATION ${SIGHTLINE_PYTHON_INSTALL_DIR}/sightline)
