# SPDX-License-Identifier: MIT
add_executable(minimal minimal.cpp)
cfddem_target(minimal)
if(CFDDEM_BUILD_TESTS)
  add_test(NAME example_minimal COMMAND minimal)
endif()
