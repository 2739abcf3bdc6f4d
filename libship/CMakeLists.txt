# capsize::ship — ship and wave physics; every model is a cont::VectorField.
file(GLOB CAPSIZE_SHIP_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/ships/*.toml)
set(CAPSIZE_BUILTIN_SHIPS_CPP ${CMAKE_CURRENT_BINARY_DIR}/builtin_ships_data.cpp)
add_custom_command(OUTPUT ${CAPSIZE_BUILTIN_SHIPS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CAPSIZE_BUILTIN_SHIPS_CPP}
          -DSHIP_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/ships
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShips.cmake
  DEPENDS ${CAPSIZE_SHIP_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedShips.cmake
  COMMENT "Embedding built-in ship files")

file(GLOB_RECURSE CAPSIZE_SHIP_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(capsize_ship ${CAPSIZE_SHIP_SOURCES} ${CAPSIZE_BUILTIN_SHIPS_CPP})
add_library(capsize::ship ALIAS capsize_ship)
set_target_properties(capsize_ship PROPERTIES EXPORT_NAME ship OUTPUT_NAME capsize_ship
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(capsize_ship PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(capsize_ship PUBLIC capsize::continuation PRIVATE tomlplusplus::tomlplusplus)
capsize_target_defaults(capsize_ship UNITY)
install(DIRECTORY include/ship DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CAPSIZE_SHIP_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/capsize/ships)
