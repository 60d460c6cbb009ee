# SPDX-License-Identifier: MIT
add_executable(duct_flow duct_flow.cpp)
cfddem_target(duct_flow)
if(CFDDEM_BUILD_TESTS)
  # The program's continuation-start path end to end on the 4-cells-per-Dh cavity (608 cells,
  # under a second): the start settles, then the run reaches the steady band at the target dt.
  # (That the result is the target dt's fixed point is tests/fluid/collocated_piso_test.cpp.)
  add_test(NAME example_duct_flow_continuation
           COMMAND duct_flow --arrangement collocated --case cavity --cells-per-dh 4 --re 500
                   --courant-start 1 --t-end 40 --steady-tol 1e-9 --threads 1)
  set_tests_properties(example_duct_flow_continuation PROPERTIES
                       PASS_REGULAR_EXPRESSION "\"start_settled\": true.*\"steady\": true")
endif()
