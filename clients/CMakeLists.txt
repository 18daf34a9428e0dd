# smps-run (C++ command-line runner) and the Python client (smps-ctl).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/smps-run/CMakeLists.txt)
  add_subdirectory(smps-run)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
