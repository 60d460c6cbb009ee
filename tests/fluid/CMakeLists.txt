# SPDX-License-Identifier: MIT
cfddem_add_test(fluid_inlet_profile_test inlet_profile_test.cpp)
cfddem_add_test(fluid_grid_test grid_test.cpp)
cfddem_add_test(fluid_piso_test piso_test.cpp)
cfddem_add_test(fluid_duct_test duct_test.cpp)
cfddem_add_test(fluid_trivial_test trivial_fluids_test.cpp)
cfddem_add_test(fluid_no_allocation_test no_allocation_test.cpp)
cfddem_add_test(fluid_output_test output_test.cpp)
