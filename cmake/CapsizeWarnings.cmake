# capsize_target_defaults(target): C++20, -Wall -Wextra (optionally -Werror), sanitizers.
add_library(capsize_build_flags INTERFACE)
target_compile_options(capsize_build_flags INTERFACE -Wall -Wextra -Wnon-virtual-dtor)
# A local that shadows a local is the mistake to catch. Clang (the fuzz build) has no
# -Wshadow=local; its -Wshadow is another rule (it also flags a parameter named as the member it
# sets, as in four_dof.hpp), so only GCC checks this, in the release build of scripts/test.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(capsize_build_flags INTERFACE -Wshadow=local)
endif()
# GCC 12 reports std::string concatenation at -O2 as overlapping memcpy (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(capsize_build_flags INTERFACE -Wno-restrict)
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

function(capsize_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:capsize_build_flags>)
endfunction()
