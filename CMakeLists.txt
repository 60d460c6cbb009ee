# SPDX-License-Identifier: MIT
# cfddem: header-only C++20 library for unresolved (volume-averaged) CFD-DEM coupling.
cmake_minimum_required(VERSION 3.25)
project(cfddem VERSION 0.1.0 DESCRIPTION "Unresolved CFD-DEM coupling, header-only" LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(CFDDEM_USE_OPENMP "Link OpenMP into cfddem::cfddem when it is found" ON)
option(CFDDEM_BUILD_TESTS "Build the unit tests (top-level builds only)" ${PROJECT_IS_TOP_LEVEL})
option(CFDDEM_BUILD_BENCH "Build the benchmarks (top-level builds only)" ${PROJECT_IS_TOP_LEVEL})
option(CFDDEM_BUILD_EXAMPLES "Build the example programs (top-level builds only)" ${PROJECT_IS_TOP_LEVEL})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(CFDDEM_USE_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
endif()

add_library(cfddem INTERFACE)
add_library(cfddem::cfddem ALIAS cfddem)
target_include_directories(cfddem INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(cfddem INTERFACE cxx_std_20)
target_link_libraries(cfddem INTERFACE Eigen3::Eigen)
set(CFDDEM_WITH_OPENMP OFF)
if(CFDDEM_USE_OPENMP AND OpenMP_CXX_FOUND)
  target_link_libraries(cfddem INTERFACE OpenMP::OpenMP_CXX)
  set(CFDDEM_WITH_OPENMP ON)
endif()

# ---- cfddem::liggghts: dem::Liggghts (include/cfddem/dem/liggghts.hpp) on LIGGGHTS 3.8 and MPI ----
# Only when both are found (Debian: libliggghts-dev, libopenmpi-dev); cfddem::cfddem never depends on
# them. One compiled file: the LIGGGHTS error trap (include/cfddem/dem/liggghts/error_trap.hpp).
option(CFDDEM_WITH_LIGGGHTS "Define cfddem::liggghts when LIGGGHTS and MPI are found" ON)
set(CFDDEM_HAVE_LIGGGHTS OFF)
if(CFDDEM_WITH_LIGGGHTS)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only
  find_package(MPI COMPONENTS CXX QUIET)
  find_path(LIGGGHTS_INCLUDE_DIR liggghts/library.h)
  find_library(LIGGGHTS_LIBRARY liggghts)
  if(MPI_CXX_FOUND AND LIGGGHTS_INCLUDE_DIR AND LIGGGHTS_LIBRARY)
    add_library(cfddem_liggghts STATIC src/dem/liggghts_error_trap.cpp)
    add_library(cfddem::liggghts ALIAS cfddem_liggghts)
    set_target_properties(cfddem_liggghts PROPERTIES EXPORT_NAME liggghts POSITION_INDEPENDENT_CODE ON)
    # installed: LIGGGHTS is found again on the consumer's machine (cfddemConfig.cmake), as the
    # imported target cfddem::liggghts_library, instead of this machine's paths
    target_link_libraries(cfddem_liggghts PUBLIC cfddem::cfddem MPI::MPI_CXX $<BUILD_INTERFACE:${LIGGGHTS_LIBRARY}>
                                                 $<INSTALL_INTERFACE:cfddem::liggghts_library>)
    target_include_directories(cfddem_liggghts SYSTEM PUBLIC $<BUILD_INTERFACE:${LIGGGHTS_INCLUDE_DIR}>)
    # C bindings only (Open MPI's C++ bindings would need libmpi_cxx)
    target_compile_definitions(cfddem_liggghts PUBLIC OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
    set(CFDDEM_HAVE_LIGGGHTS ON)
    message(STATUS "cfddem::liggghts: LIGGGHTS ${LIGGGHTS_LIBRARY}, MPI ${MPI_CXX_VERSION}")
  else()
    message(STATUS "cfddem::liggghts: LIGGGHTS or MPI not found, dem::Liggghts not built (bash scripts/install-deps.sh)")
  endif()
endif()

# ---- install + export: find_package(cfddem) ----
install(TARGETS cfddem EXPORT cfddemTargets)
install(DIRECTORY include/cfddem DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(CFDDEM_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/cfddem)
install(EXPORT cfddemTargets NAMESPACE cfddem:: DESTINATION ${CFDDEM_CMAKE_DIR})
configure_package_config_file(cmake/cfddemConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cfddemConfig.cmake INSTALL_DESTINATION ${CFDDEM_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cfddemConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/cfddemConfig.cmake ${PROJECT_BINARY_DIR}/cfddemConfigVersion.cmake
  DESTINATION ${CFDDEM_CMAKE_DIR})
# cfddem::liggghts (its error trap, a static library) in its own export set: cfddemConfig.cmake
# includes it only when the consumer has LIGGGHTS and MPI too
if(CFDDEM_HAVE_LIGGGHTS)
  install(TARGETS cfddem_liggghts EXPORT cfddemLiggghtsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT cfddemLiggghtsTargets NAMESPACE cfddem:: DESTINATION ${CFDDEM_CMAKE_DIR})
endif()

if(PROJECT_IS_TOP_LEVEL)
  include(cmake/cfddem_warnings.cmake)
  # Every program of ours (examples, benchmarks, tests) lands in <build>/bin.
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

if(CFDDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CFDDEM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(CFDDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
