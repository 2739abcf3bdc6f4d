# capsize_target_defaults(target): C++20, -Wall -Wextra (optionally -Werror), sanitizers.
add_library(capsize_build_flags INTERFACE)
target_compile_options(capsize_build_flags INTERFACE -Wall -Wextra -Wnon-virtual-dtor)
# A local that shadows a local is the mistake to catch. Clang (the fuzz build) has no
# -Wshadow=local; its -Wshadow is another rule (it also flags a parameter named as the member it
# sets, as in four_dof.hpp), so only GCC checks this, in the release build of scripts/test.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(capsize_build_flags INTERFACE -Wshadow=local)
endif()
# GCC 12 reports std::string concatenation at -O2 as overlapping memcpy (GCC bug 105651) and,
# once a unity batch inlines more of it, as a memcpy out of the string's bounds (the same
# false positive through -Warray-bounds and -Wstringop-overflow, e.g. ship_file.cpp's
# "..." + std::string + "...").
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(capsize_build_flags INTERFACE -Wno-restrict -Wno-array-bounds
                         -Wno-stringop-overflow)
endif()
if(CAPSIZE_WERROR)
  target_compile_options(capsize_build_flags INTERFACE -Werror)
endif()
# Fuzzing (fuzz/): every library and program carries libFuzzer's coverage instrumentation
# (fuzzer-no-link); only the fuzz targets link libFuzzer's main (-fsanitize=fuzzer, fuzz/).
# A finding is only as good as the checks that see it, so fuzzing implies ASan and UBSan.
if(CAPSIZE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CAPSIZE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT CAPSIZE_SANITIZE)
    set(CAPSIZE_SANITIZE "address,undefined" CACHE STRING "" FORCE)
  endif()
  target_compile_options(capsize_build_flags INTERFACE -fsanitize=fuzzer-no-link)
  target_link_options(capsize_build_flags INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(CAPSIZE_SANITIZE)
  target_compile_options(capsize_build_flags INTERFACE -fsanitize=${CAPSIZE_SANITIZE}
                         -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(capsize_build_flags INTERFACE -fsanitize=${CAPSIZE_SANITIZE})
  # UBSan's alignment and null checks double the compile time of Eigen-heavy code (every
  # inlined coefficient access is instrumented) and add nothing here: a null dereference is a
  # SEGV that ASan reports with its stack, and the sanitizer build keeps Eigen's assertions
  # (no NDEBUG), which check the alignment of its fixed-size objects. pointer-overflow,
  # object-size and vptr are left out for the same reason (connection_solver.cpp at -O1 -g1:
  # 44 s with them, 24 s without, 29 s with ASan alone): ASan checks every out-of-bounds access
  # that object-size can see, and pointer arithmetic wrapping around the address space is not
  # a failure mode of this code. The checks that stay: signed overflow, shifts, bounds of
  # arrays, division by zero, float-to-int overflow, invalid bool/enum values, unreachable.
  if(CAPSIZE_SANITIZE MATCHES "undefined" AND CAPSIZE_SANITIZE_SKIP)
    target_compile_options(capsize_build_flags INTERFACE -fno-sanitize=${CAPSIZE_SANITIZE_SKIP})
  endif()
endif()

# Build time (CI runs the whole build twice on 2 cores, release and sanitizers):
# - precompiled headers: half the compile time of a CLI or test file went to parsing the same
#   Eigen, standard-library, CLI11, JSON and GoogleTest headers (g++ -ftime-report on
#   cmd_chart.cpp: parsing 57 %); each target precompiles the third-party headers it uses once;
# - unity builds of the libraries and the CLI: the Eigen instantiations that every file of a
#   layer shares (LU, eigensolvers, sparse matrices, AutoDiff) are compiled once per batch of
#   8 files instead of once per file. Names local to a file (anonymous namespaces) must then be
#   unique within its layer: shared helpers live in one header (cont/core/types.hpp kPi, kNaN;
#   ship/math/constants.hpp; cont::format_number; ...). The README's Performance section has
#   the measured times.
option(CAPSIZE_PRECOMPILE_HEADERS "Precompile the third-party headers of every target" ON)
option(CAPSIZE_UNITY_BUILD "Compile the libraries and the CLI as unity batches" ON)
set(CAPSIZE_PCH_COMMON <algorithm> <cmath> <complex> <functional> <limits> <map> <memory>
    <optional> <sstream> <string> <vector> <Eigen/Dense> <Eigen/Sparse>)

# capsize_target_defaults(target [UNITY] [PCH header...]): C++20, the warning and sanitizer
# flags, a unity build if UNITY is given, and the common precompiled headers plus the extra
# ones given (e.g. <gtest/gtest.h>).
function(capsize_target_defaults target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "UNITY" "" "")
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:capsize_build_flags>)
  if(CAPSIZE_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} PRIVATE ${CAPSIZE_PCH_COMMON} ${arg_UNPARSED_ARGUMENTS})
  endif()
  if(arg_UNITY AND CAPSIZE_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()
