# The reduced benchmark (bench/run_benchmarks.py --quick) run into the build
# tree, then the ranking that the full benchmark finds asserted on it. Needs
# Debian's python3 with numpy and matplotlib; without them the tests are not
# added.
find_program(SMPS_BENCH_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SMPS_BENCH_PYTHON)
  execute_process(COMMAND ${SMPS_BENCH_PYTHON} -c "import numpy, matplotlib"
    RESULT_VARIABLE _smps_bench_py OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT SMPS_BENCH_PYTHON OR NOT _smps_bench_py EQUAL 0)
  message(STATUS "bench tests skipped: /usr/bin/python3 with numpy and matplotlib not found")
  return()
endif()

set(_quick ${CMAKE_CURRENT_BINARY_DIR}/quick)
add_test(NAME bench_quick_run
  COMMAND ${SMPS_BENCH_PYTHON} ${PROJECT_SOURCE_DIR}/bench/run_benchmarks.py --quick
          --out ${_quick} --binary $<TARGET_FILE:smps-run>)
set_tests_properties(bench_quick_run PROPERTIES LABELS bench TIMEOUT 240 FIXTURES_SETUP bench_quick)
add_test(NAME bench_ranking
  COMMAND ${SMPS_BENCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_ranking.py ${_quick}/results.json)
set_tests_properties(bench_ranking PROPERTIES LABELS bench TIMEOUT 60 FIXTURES_REQUIRED bench_quick)
