# SPDX-License-Identifier: MIT
# Benchmarks: Google Benchmark microbenchmarks per hot kernel and the run-time-versus-error programs.
find_package(benchmark REQUIRED)
foreach(area core dem fluid models coupling)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
