# sedrans: DEM-RANS reference implementation of Duran, Andreotti & Claudin (2012).
cmake_minimum_required(VERSION 3.25)
project(sedrans VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEDRANS_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(SEDRANS_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(SEDRANS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SEDRANS_SANITIZE)
  # -fno-sanitize-recover: undefined behaviour fails the test instead of printing a line
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)
# No contraction of a * b + c into fused multiply-adds anywhere: GCC's default
# in ISO C++ mode, not Clang's (-ffp-contract=on), which would otherwise fuse
# in the FMA-capable clones of the coupling kernels (target_clones), so that
# a Clang build's coupled runs would round differently on CPUs with and
# without FMA. (The DEM engine gives the same values with either compiler;
# the coupled runs of a GCC and a Clang build still differ in the last
# digits from the first fluid step: docs/engine.md, "Determinism".)
add_compile_options(-ffp-contract=off)

# ---- dependencies: a missing one stops here with the Debian package to install
macro(sedrans_require found what debpkg)
  if(NOT ${found})
    message(FATAL_ERROR
      "sedrans needs ${what}, which was not found.\n"
      "Install it with:  sudo apt-get install -y ${debpkg}\n"
      "(or run 'make deps' as root, which installs every missing package)")
  endif()
endmacro()

find_package(Eigen3 3.3 NO_MODULE QUIET)
sedrans_require(Eigen3_FOUND "Eigen3 (>= 3.3)" libeigen3-dev)
find_package(GSL QUIET)
sedrans_require(GSL_FOUND "GSL" libgsl-dev)
find_package(Boost 1.70 QUIET COMPONENTS unit_test_framework)
sedrans_require(Boost_FOUND "Boost.Test (unit_test_framework)" libboost-test-dev)
find_package(toml11 3 QUIET)
sedrans_require(toml11_FOUND "toml11 (TOML scene parser)" libtoml11-dev)
# gnuplot renders the report's figures (make validate installs it); the
# build and make test do not need it.
find_program(GNUPLOT_EXECUTABLE gnuplot)
if(NOT GNUPLOT_EXECUTABLE)
  message(STATUS "gnuplot not found: the build and the tests do not need it, make validate does (gnuplot-nox)")
endif()
find_package(Threads REQUIRED)

set(SEDRANS_DATA_DIR "${CMAKE_SOURCE_DIR}/data")
set(SEDRANS_SOURCE_DIR "${CMAKE_SOURCE_DIR}")

# ---- Boost.Test helper: one executable per area, one ctest entry per suite
enable_testing()
function(sedrans_add_boost_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;SUITES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
    SEDRANS_DATA_DIR="${SEDRANS_DATA_DIR}" SEDRANS_SOURCE_DIR="${SEDRANS_SOURCE_DIR}")
  if(T_SUITES)
    foreach(s IN LISTS T_SUITES)
      add_test(NAME ${name}.${s} COMMAND ${name} --run_test=${s} --log_level=test_suite)
      if(T_LABELS)
        set_tests_properties(${name}.${s} PROPERTIES LABELS "${T_LABELS}")
      endif()
    endforeach()
  else()
    add_test(NAME ${name} COMMAND ${name} --log_level=test_suite)
    if(T_LABELS)
      set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
    endif()
  endif()
endfunction()

add_subdirectory(src/core)
add_subdirectory(models)
add_subdirectory(src/fluid)
add_subdirectory(src/dem)
add_subdirectory(src/coupling)
add_subdirectory(src/diagnostics)
add_subdirectory(src/scene)
add_subdirectory(src/app)
add_subdirectory(src/bench)
add_subdirectory(validation)
add_subdirectory(tests)
