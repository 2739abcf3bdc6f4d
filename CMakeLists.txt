cmake_minimum_required(VERSION 3.20)
project(capsize VERSION 0.1.0 DESCRIPTION "Bifurcation analysis of ship capsize in following and quartering seas"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CAPSIZE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CAPSIZE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CAPSIZE_WERROR "Treat compiler warnings as errors" OFF)
set(CAPSIZE_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(CAPSIZE_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies the sanitizers)" OFF)
set(CAPSIZE_SANITIZE_SKIP "alignment,null,pointer-overflow,vptr,object-size" CACHE STRING
    "UBSan checks left out of a sanitizer build (see cmake/CapsizeWarnings.cmake)")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CapsizeDependencies)
include(CapsizeWarnings)

add_subdirectory(continuation)
add_subdirectory(libship)
add_subdirectory(analyses)

if(CAPSIZE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CAPSIZE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(CAPSIZE_FUZZ)
  add_subdirectory(fuzz)
endif()

include(CapsizeInstall)
