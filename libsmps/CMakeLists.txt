# libsmps, in three layers so that the numerics depend on nothing but Eigen,
# SuiteSparse, HYPRE (with the MPI it is built with) and OpenMP:
#   smps::core   the numerics, one folder per stage of the pipeline (in the
#                order data flows): setup, particles, neighbors, operators,
#                surface, pressure, step, run
#   smps::io     file observers: VTU/PVD and CSV frames, diagnostics.csv, run.json
#   smps::scene  protobuf scene (smps.v1.Scene) -> SceneSetup, --set overrides
set(SMPS_CORE_STAGES setup particles neighbors operators surface pressure step run)
set(SMPS_CORE_SOURCES)
foreach(stage ${SMPS_CORE_STAGES})
  file(GLOB _stage_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${stage}/*.cpp)
  list(APPEND SMPS_CORE_SOURCES ${_stage_sources})
endforeach()
file(GLOB SMPS_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp)
file(GLOB SMPS_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/scene/*.cpp)

add_library(smps_core ${SMPS_CORE_SOURCES})
add_library(smps::core ALIAS smps_core)
target_include_directories(smps_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(smps_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE CHOLMOD::CHOLMOD HYPRE::HYPRE)
target_compile_options(smps_core PRIVATE -Wall -Wextra)

add_library(smps_io ${SMPS_IO_SOURCES})
add_library(smps::io ALIAS smps_io)
target_link_libraries(smps_io PUBLIC smps_core)
target_compile_options(smps_io PRIVATE -Wall -Wextra)
# Checkpoints record the version that wrote them and refuse any other.
set_source_files_properties(src/io/checkpoint.cpp PROPERTIES COMPILE_DEFINITIONS SMPS_VERSION="${PROJECT_VERSION}")

add_library(smps_scene ${SMPS_SCENE_SOURCES})
add_library(smps::scene ALIAS smps_scene)
target_link_libraries(smps_scene PUBLIC smps_core smps_messages)
target_compile_options(smps_scene PRIVATE -Wall -Wextra)

# Installed and exported under the names the docs give: smps::core,
# smps::io, smps::scene (and smps::messages, which smps::scene needs).
set_target_properties(smps_core PROPERTIES EXPORT_NAME core)
set_target_properties(smps_io PROPERTIES EXPORT_NAME io)
set_target_properties(smps_scene PROPERTIES EXPORT_NAME scene)
set_target_properties(smps_messages PROPERTIES EXPORT_NAME messages)

install(TARGETS smps_core smps_io smps_scene smps_messages EXPORT smpsTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/smps DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_BINARY_DIR}/messages/cpp/smps DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.pb.h")
install(EXPORT smpsTargets NAMESPACE smps:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smps)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/smpsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/smpsConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smps)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/smpsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/smpsConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/smpsConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/FindCHOLMOD.cmake ${PROJECT_SOURCE_DIR}/cmake/FindHYPRE.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smps)
