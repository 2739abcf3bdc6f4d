# One GoogleTest executable per layer (tests/<layer>/*.cpp), discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

function(capsize_test_suite name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    CAPSIZE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CAPSIZE_CLI="$<TARGET_FILE:capsize>")
  capsize_target_defaults(${name} <gtest/gtest.h>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

capsize_test_suite(test_continuation continuation capsize::continuation)
capsize_test_suite(test_ship ship capsize::ship)
capsize_test_suite(test_analyses analyses capsize::analyses)
capsize_test_suite(test_cli cli capsize::analyses nlohmann_json::nlohmann_json)
if(TARGET test_cli)
  add_dependencies(test_cli capsize)
endif()

# The installed package works for an outside project (examples/outside_project).
if(NOT CAPSIZE_SANITIZE)
  add_test(NAME install_and_find_package
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
  set_tests_properties(install_and_find_package PROPERTIES TIMEOUT 900)

  # The README's fast examples run and print the figures it shows (scripts/readme_examples;
  # --slow runs the marked long ones). Release build only: the commands' code runs under the
  # sanitizers in test_cli.
  add_test(NAME readme_examples
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/readme_examples
                   --capsize $<TARGET_FILE:capsize>)
  # COST: the longest test, started first so that it runs beside the others.
  set_tests_properties(readme_examples PROPERTIES TIMEOUT 600 COST 1000)
endif()
