# Python tests (pytest under ctest, label "python"): the client against real
# smps-service processes, each on its own udpm port. One ctest entry per file
# so that ctest -j runs them side by side.
file(GLOB SMPS_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${SMPS_PYTHON_TESTS})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python.${name}
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${test_file}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES
    LABELS python
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/clients/python:${SMPS_PYTHON_OUT};SMPS_BIN=${CMAKE_BINARY_DIR}/bin;PYTHONDONTWRITEBYTECODE=1")
endforeach()
