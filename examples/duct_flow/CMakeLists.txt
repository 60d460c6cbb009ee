# SPDX-License-Identifier: MIT
add_executable(duct_flow duct_flow.cpp)
cfddem_target(duct_flow)
