cmake_minimum_required(VERSION 3.20)
project(eisph LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EISPH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(EISPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(EISPH_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(muparser REQUIRED)
# gmsh (Debian: gmsh libgmsh-dev) makes the particles of [mesh] cases: its C++
# API meshes a .geo or reads a .msh (geometry/gmsh_mesh.cpp).
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY gmsh)
if(NOT GMSH_INCLUDE_DIR OR NOT GMSH_LIBRARY)
  message(FATAL_ERROR "gmsh not found (gmsh.h and libgmsh): install the Debian packages 'gmsh libgmsh-dev' "
                      "(scripts/setup.sh does), or pass -DGMSH_INCLUDE_DIR=... -DGMSH_LIBRARY=...")
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3 -march=x86-64-v2)
endif()
if(EISPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# One library per layer would be tidier on paper; one core library whose
# sources are grouped by layer (src/<layer>/) keeps the build simple.
file(GLOB_RECURSE EISPH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER EISPH_CORE_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
add_library(eisph_core STATIC ${EISPH_CORE_SOURCES})
target_include_directories(eisph_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(eisph_core PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt muparser::muparser ${GMSH_LIBRARY})
target_include_directories(eisph_core SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
target_compile_definitions(eisph_core PUBLIC EISPH_VERSION="${PROJECT_VERSION}"
  EISPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(eisph src/app/main.cpp)
target_link_libraries(eisph PRIVATE eisph_core)

if(EISPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB EISPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(eisph_tests ${EISPH_TEST_SOURCES})
  target_link_libraries(eisph_tests PRIVATE eisph_core GTest::gtest GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(eisph_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()

if(EISPH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB EISPH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  if(EISPH_BENCH_SOURCES)
    add_executable(eisph_bench ${EISPH_BENCH_SOURCES})
    target_link_libraries(eisph_bench PRIVATE eisph_core benchmark::benchmark)
  endif()
endif()
