# SPDX-License-Identifier: MIT
# Tests of the fluid-particle interaction models, one executable per model kind.
cfddem_add_test(models_drag_test
  drag/stokes_test.cpp drag/schiller_naumann_test.cpp drag/di_felice_test.cpp drag/koch_hill_ladd_test.cpp
  drag/gidaspow_test.cpp drag/beetstra_test.cpp drag/drag_properties_test.cpp)
cfddem_add_test(models_lift_test
  lift/mei_test.cpp lift/saffman_mei_test.cpp lift/magnus_test.cpp lift/lift_direction_test.cpp)
cfddem_add_test(models_force_test force/explicit_forces_test.cpp force/basset_test.cpp)
cfddem_add_test(models_void_fraction_test void_fraction/void_fraction_test.cpp)
cfddem_add_test(models_smoothing_test smoothing/constant_diffusion_test.cpp)
# Counts heap allocations globally, so it is its own executable.
cfddem_add_test(models_no_allocation_test no_allocation_test.cpp)
cfddem_add_test(models_breakdown_test breakdown_test.cpp)
