cmake_minimum_required(VERSION 3.20)
project(smps VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# sqrt and the like set no errno: without this each inlined sqrt keeps a
# branch to the library call for a negative argument.
add_compile_options(-fno-math-errno)

option(SMPS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SMPS_BUILD_TESTS "Build the test suite" ON)
option(SMPS_BUILD_SERVICE "Build smps-service (needs LCM)" ON)

if(SMPS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(spdlog REQUIRED)
find_package(Protobuf REQUIRED)
find_package(PkgConfig REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(CHOLMOD REQUIRED)
find_package(HYPRE REQUIRED)

include(GNUInstallDirs)

add_subdirectory(messages)
add_subdirectory(libsmps)
add_subdirectory(clients)
if(SMPS_BUILD_SERVICE)
  pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
  add_subdirectory(messages/lcm)
  add_subdirectory(service)
endif()

if(SMPS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
