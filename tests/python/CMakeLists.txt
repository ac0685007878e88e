# The Python package's tests: pytest (Debian's python3-pytest) against the build tree's module, one
# CTest entry for the whole suite, and one for the package installed by `cmake --install`.
if(NOT TARGET sightline_python)
  return()
endif()
execute_process(COMMAND ${SIGHTLINE_PYTHON_EXECUTABLE} -c "import pytest" RESULT_VARIABLE pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(pytest_missing)
  message(STATUS "Sightline Python tests: off (pytest not importable by ${SIGHTLINE_PYTHON_EXECUTABLE}; Debian: python3-pytest)")
  return()
endif()
set(python_test_env
  PYTHONPATH=${PROJECT_BINARY_DIR}/python
  SIGHTLINE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  SIGHTLINE_BUILD_DIR=${PROJECT_BINARY_DIR}
  PYTHONDONTWRITEBYTECODE=1)
# -p no:cacheprovider: nothing written into the source tree.
add_test(NAME Python.Pytest
  COMMAND ${SIGHTLINE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Python.Pytest PROPERTIES LABELS python TIMEOUT 900 ENVIRONMENT "${python_test_env}")
add_test(NAME Python.InstalledPackageImportsFromItsPrefix
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_package_test.sh ${PROJECT_BINARY_DIR} ${SIGHTLINE_PYTHON_EXECUTABLE}
          ${SIGHTLINE_PYTHON_INSTALL_DIR} ${PROJECT_SOURCE_DIR}/data/default/scene.json)
set_tests_properties(Python.InstalledPackageImportsFromItsPrefix PROPERTIES LABELS "python;package" TIMEOUT 300)
