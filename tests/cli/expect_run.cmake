cmake_minimum_required(VERSION 3.20)
# Runs PROGRAM with ARGS ('|'-separated; @WORKDIR@ is replaced) in a fresh
# WORKDIR and checks its exit code, its output, and the files it leaves.
#   EXPECT_CODE    exit code
#   EXPECT_OUTPUT  regular expression the combined stdout+stderr must match
#   EXPECT_FILES   '|'-separated paths under WORKDIR that must exist
#   EXPECT_JSON    regular expression WORKDIR/JSON_FILE must match
string(REPLACE "|" ";" args "${ARGS}")
string(REPLACE "@WORKDIR@" "${WORKDIR}" args "${args}")
file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
execute_process(COMMAND "${PROGRAM}" ${args}
  WORKING_DIRECTORY "${WORKDIR}"
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
set(all "${out}${err}")
message("smps-run ${args}\n--- exit ${code}, output:\n${all}---")
if(NOT "${code}" STREQUAL "${EXPECT_CODE}")
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECT_CODE}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT all MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "output does not match: ${EXPECT_OUTPUT}")
endif()
if(DEFINED EXPECT_FILES)
  string(REPLACE "|" ";" files "${EXPECT_FILES}")
  foreach(f ${files})
    if(NOT EXISTS "${WORKDIR}/${f}")
      message(FATAL_ERROR "missing ${f}")
    endif()
  endforeach()
endif()
if(DEFINED EXPECT_JSON)
  file(READ "${WORKDIR}/${JSON_FILE}" json)
  if(NOT json MATCHES "${EXPECT_JSON}")
    message(FATAL_ERROR "${JSON_FILE} does not match ${EXPECT_JSON}:\n${json}")
  endif()
endif()
