# SPDX-License-Identifier: MIT
# packed_bed: the fixed-bed (Ergun) and fluidisation validations (docs/packed_bed.md). Needs
# nlohmann-json (Debian nlohmann-json3-dev); without it the example is skipped.
find_package(nlohmann_json CONFIG QUIET)
if(nlohmann_json_FOUND)
  add_executable(packed_bed packed_bed.cpp)
  cfddem_target(packed_bed)
  target_link_libraries(packed_bed PRIVATE nlohmann_json::nlohmann_json)
else()
  message(STATUS "packed_bed: nlohmann_json not found, example skipped (bash scripts/install-deps.sh)")
endif()
if(nlohmann_json_FOUND AND CFDDEM_BUILD_TESTS)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  if(Python3_FOUND)
    set(pb ${CMAKE_CURRENT_SOURCE_DIR})
    # A reduced column: 400 beads in a column of 8 diameters, 4 cells across (h = 2 d), one thread.
    set(reduced "particles=400 column_width_d=8 cells_across=4 column_cells=10 fill_settle_time=0.25 threads=1")
    # The fixed bed at three velocities up to u_mf/2 with the four drag laws, each fluid arrangement:
    # the pressure drop against Ergun at the bed's porosity, the laws' common shortfall against their
    # uniform-bed values, the momentum bookkeeping (check_run.py states the tolerances).
    foreach(arr collocated staggered)
      add_test(NAME example_packed_bed_fixed_${arr}
               COMMAND sh -c "rm -rf run_fixed_${arr} && $<TARGET_FILE:packed_bed> --out run_fixed_${arr} --run ergun \
fluid=${arr} ergun_points=3 ${reduced} 2>/dev/null >/dev/null && ${Python3_EXECUTABLE} ${pb}/check_run.py fixed run_fixed_${arr}"
               WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    endforeach()
    # The same bed fluidised: up to 4 u_mf (Wen & Yu) in 0.8 s, 0.4 s there, down in 0.8 s; the
    # pressure drop at the top of the ramp against the buoyant weight per area.
    add_test(NAME example_packed_bed_fluidised
             COMMAND sh -c "rm -rf run_fluid && $<TARGET_FILE:packed_bed> --out run_fluid --run fluidisation \
ramp_peak=4 ramp_up_time=0.8 ramp_hold_time=0.4 ramp_down_time=0.8 ${reduced} 2>/dev/null >/dev/null && \
${Python3_EXECUTABLE} ${pb}/check_run.py fluidised run_fluid"
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    # Bad input names the entry, its value and its range.
    add_test(NAME example_packed_bed_bad_input
             COMMAND $<TARGET_FILE:packed_bed> --out run_bad particles=3
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(example_packed_bed_bad_input PROPERTIES
                         PASS_REGULAR_EXPRESSION "particles \\(from the command line\\): value = 3 out of range \\[10, 200000\\]")
  endif()
endif()
