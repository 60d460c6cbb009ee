# SPDX-License-Identifier: MIT
# Tests of the coupling layer.
cfddem_add_test(coupling_force_set_test force_set_test.cpp)
cfddem_add_test(coupling_momentum_test momentum_test.cpp)
cfddem_add_test(coupling_coupler_quiescent_test coupler_quiescent_test.cpp)
cfddem_add_test(coupling_coupler_seams_test coupler_seams_test.cpp)
cfddem_add_test(coupling_coupler_two_way_test coupler_two_way_test.cpp)
