# smps-service: the library on the LCM bus. Everything but main() is in
# smps_service_lib so that the tests drive the same code in-process.
file(GLOB SMPS_SERVICE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# GLib (which LCM already needs) for HMAC-SHA256, the MAC of commands.
pkg_check_modules(SMPS_GLIB REQUIRED IMPORTED_TARGET glib-2.0)

add_library(smps_service_lib STATIC ${SMPS_SERVICE_SOURCES})
target_include_directories(smps_service_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(smps_service_lib PUBLIC smps_core smps_io smps_scene smps_messages smps_lcm_types spdlog::spdlog PkgConfig::LCM PkgConfig::SMPS_GLIB)
target_compile_options(smps_service_lib PRIVATE -Wall -Wextra)

add_executable(smps-service main.cpp)
target_link_libraries(smps-service PRIVATE smps_service_lib)
target_compile_options(smps-service PRIVATE -Wall -Wextra)
set_target_properties(smps-service PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS smps-service RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The per-frame cost of publishing, split by thread (see docs/SERVICE.md).
add_executable(smps-service-frame-cost bench/frame_cost.cpp)
target_link_libraries(smps-service-frame-cost PRIVATE smps_service_lib)
set_target_properties(smps-service-frame-cost PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
