cmake_minimum_required(VERSION 3.22)
project(bubbledem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# All dependencies come from Debian's packages (tools/setup.sh installs them).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)  # double precision build
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(spdlog REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
find_package(PNG)
# Debian's Qhull (libqhull-dev): the convex hull of every shape (src/geometry/convex_hull.cpp).
find_package(Qhull REQUIRED)

file(GLOB_RECURSE BUBBLEDEM_SOURCES CONFIGURE_DEPENDS
  src/base/*.cpp src/model/*.cpp src/geometry/*.cpp src/physics/*.cpp src/run/*.cpp src/study/*.cpp
  src/io/*.cpp)
add_library(bubbledem_core ${BUBBLEDEM_SOURCES})
target_include_directories(bubbledem_core PUBLIC include PRIVATE src)
# -Wno-restrict: GCC 12 false positive in std::string concatenation (GCC bug 105329).
target_compile_options(bubbledem_core PRIVATE -Wall -Wextra -Wpedantic -Wno-restrict)
target_link_libraries(bubbledem_core PUBLIC PkgConfig::BULLET Eigen3::Eigen spdlog::spdlog
  nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus PRIVATE assimp::assimp Qhull::qhull_r)
target_compile_definitions(bubbledem_core PUBLIC
  BUBBLEDEM_ASSET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets/meshes")

file(GLOB_RECURSE BUBBLEDEM_RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cpp)
if(BUBBLEDEM_RENDER_SOURCES)
  add_library(bubbledem_render ${BUBBLEDEM_RENDER_SOURCES})
  target_include_directories(bubbledem_render PUBLIC include PRIVATE src)
  target_compile_options(bubbledem_render PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(bubbledem_render PUBLIC bubbledem_core PkgConfig::OSMESA PNG::PNG)
endif()

file(GLOB_RECURSE BUBBLEDEM_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(bubbledem ${BUBBLEDEM_APP_SOURCES})
target_include_directories(bubbledem PRIVATE src)
target_compile_options(bubbledem PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(bubbledem PRIVATE bubbledem_core CLI11::CLI11)
if(TARGET bubbledem_render)
  target_link_libraries(bubbledem PRIVATE bubbledem_render)
endif()

file(GLOB_RECURSE BUBBLEDEM_BENCH_SOURCES CONFIGURE_DEPENDS tools/*.cpp)
# quickhull_hull.cpp is bench_convex_hull's part (the former hull it times), not a tool.
list(FILTER BUBBLEDEM_BENCH_SOURCES EXCLUDE REGEX "/tools/(bench_convex_hull|quickhull_hull)\\.cpp$")
# tools/fuzz/: the libFuzzer harnesses, only with -DBUBBLEDEM_FUZZ=ON (tools/fuzz.sh).
list(FILTER BUBBLEDEM_BENCH_SOURCES EXCLUDE REGEX "/tools/fuzz/")
foreach(bench_src ${BUBBLEDEM_BENCH_SOURCES})
  get_filename_component(bench_name ${bench_src} NAME_WE)
  add_executable(${bench_name} ${bench_src})
  target_link_libraries(${bench_name} PRIVATE bubbledem_core)
endforeach()
# make_grain's files must be the same bytes on any machine: no fused multiply-add.
target_compile_options(make_grain PRIVATE -ffp-contract=off)
add_executable(bench_convex_hull tools/bench_convex_hull.cpp tools/quickhull_hull.cpp)
target_link_libraries(bench_convex_hull PRIVATE bubbledem_core)

option(BUBBLEDEM_FUZZ "libFuzzer harnesses in tools/fuzz (clang; tools/fuzz.sh)" OFF)
if(BUBBLEDEM_FUZZ)
  add_subdirectory(tools/fuzz)
endif()

enable_testing()
find_package(Catch2 REQUIRED)
include(Catch)
file(GLOB_RECURSE BUBBLEDEM_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
add_executable(bubbledem_tests ${BUBBLEDEM_TEST_SOURCES})
# tools/fuzz: the fuzz targets' readers, which tests/fuzz replays the fuzzers' findings through.
target_include_directories(bubbledem_tests PRIVATE src tests tools/fuzz)
target_link_libraries(bubbledem_tests PRIVATE bubbledem_core Catch2::Catch2)
if(TARGET bubbledem_render)
  target_link_libraries(bubbledem_tests PRIVATE bubbledem_render)
endif()
target_compile_definitions(bubbledem_tests PRIVATE
  BUBBLEDEM_BINARY="$<TARGET_FILE:bubbledem>"
  BUBBLEDEM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  BUBBLEDEM_MAKE_GRAIN="$<TARGET_FILE:make_grain>"
  BUBBLEDEM_GRAIN_CACHE="${CMAKE_CURRENT_BINARY_DIR}/test_grains")
add_dependencies(bubbledem_tests bubbledem make_grain)
catch_discover_tests(bubbledem_tests)
# The source tree's layers and file sizes (tools/check_layers.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME "layout: includes go down the layers; no file over 400 lines, no function over 60"
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers.py
                 ${CMAKE_CURRENT_SOURCE_DIR})
