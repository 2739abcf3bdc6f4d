# capsize::continuation — the numerical engine. Knows nothing about ships.
file(GLOB_RECURSE CAPSIZE_CONT_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(capsize_continuation ${CAPSIZE_CONT_SOURCES})
add_library(capsize::continuation ALIAS capsize_continuation)
set_target_properties(capsize_continuation PROPERTIES EXPORT_NAME continuation
                      OUTPUT_NAME capsize_continuation POSITION_INDEPENDENT_CODE ON)
target_include_directories(capsize_continuation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(capsize_continuation
  PUBLIC Eigen3::Eigen
  PRIVATE SuiteSparse::UMFPACK SuiteSparse::KLU NLopt::nlopt_cxx
          SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixsparse_shared
          SUNDIALS::sunlinsolklu_shared)
capsize_target_defaults(capsize_continuation UNITY)
# Its multiplier tests differ from orbit_continuation.cpp's under the same names (issue 16: one
# continuation driver for both); until they are one, it is compiled on its own.
set_source_files_properties(src/periodic/shooting_continuation.cpp PROPERTIES
                            SKIP_UNITY_BUILD_INCLUSION ON)
install(DIRECTORY include/cont DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
