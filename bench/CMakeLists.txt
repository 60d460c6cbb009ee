# SPDX-License-Identifier: MIT
# Benchmarks: Google Benchmark microbenchmarks per hot kernel and the run-time-versus-error programs.
find_package(benchmark REQUIRED)
foreach(area core dem fluid models coupling)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
# The Pareto-plot script of the run-time-against-error study, on hand-made CSVs (needs gnuplot).
if(CFDDEM_BUILD_TESTS)
  find_program(CFDDEM_GNUPLOT gnuplot)
  if(CFDDEM_GNUPLOT)
    add_test(NAME bench_pareto_plots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_pareto_plots.sh)
  endif()
endif()
