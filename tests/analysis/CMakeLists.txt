# SPDX-License-Identifier: MIT
cfddem_add_test(analysis_richardson_test richardson_test.cpp)
cfddem_add_test(analysis_flow_measures_test flow_measures_test.cpp)
