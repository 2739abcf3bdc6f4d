# capsize::analyses — workflows users run, and the `capsize` command-line program.
file(GLOB_RECURSE CAPSIZE_ANALYSES_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(capsize_analyses ${CAPSIZE_ANALYSES_SOURCES})
add_library(capsize::analyses ALIAS capsize_analyses)
set_target_properties(capsize_analyses PROPERTIES EXPORT_NAME analyses OUTPUT_NAME capsize_analyses
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(capsize_analyses PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# nlohmann::json is part of the public API: run metadata and result objects are JSON.
target_link_libraries(capsize_analyses PUBLIC capsize::ship capsize::continuation
                      nlohmann_json::nlohmann_json PRIVATE NLopt::nlopt_cxx)
target_compile_definitions(capsize_analyses PRIVATE
  CAPSIZE_VERSION="${PROJECT_VERSION}"
  CAPSIZE_PLOT_SCRIPT_DIR_BUILD="${PROJECT_SOURCE_DIR}/scripts"
  CAPSIZE_PLOT_SCRIPT_DIR_INSTALL="${CMAKE_INSTALL_FULL_DATADIR}/capsize/scripts")
capsize_target_defaults(capsize_analyses UNITY <nlohmann/json.hpp>)
install(DIRECTORY include/analyses DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The commands and the command-line parser are a library apart from main() so that the fuzz
# target fuzz/fuzz_command_line.cpp parses exactly as the program does.
file(GLOB_RECURSE CAPSIZE_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
list(REMOVE_ITEM CAPSIZE_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(capsize_cli STATIC ${CAPSIZE_CLI_SOURCES})
target_include_directories(capsize_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(capsize_cli PUBLIC capsize::analyses CLI11::CLI11 nlohmann_json::nlohmann_json)
capsize_target_defaults(capsize_cli UNITY <CLI/CLI.hpp> <nlohmann/json.hpp>)
add_executable(capsize cli/main.cpp)
target_link_libraries(capsize PRIVATE capsize_cli)
capsize_target_defaults(capsize)
set_target_properties(capsize PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)  # one file
