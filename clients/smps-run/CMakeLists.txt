# smps-run: runs one scene file to its end time and writes the output folder.
add_executable(smps-run main.cpp)
target_link_libraries(smps-run PRIVATE smps_core smps_io smps_scene spdlog::spdlog)
target_compile_options(smps-run PRIVATE -Wall -Wextra)
# Every executable of the project lands in one folder (the service too).
set_target_properties(smps-run PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS smps-run RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
