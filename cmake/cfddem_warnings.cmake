# SPDX-License-Identifier: MIT
# Warning flags for cfddem's own targets only (tests, examples, benchmarks); consumers are untouched.
add_library(cfddem_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(cfddem_warnings INTERFACE -Wall -Wextra -Wpedantic)
endif()

# cfddem_target(<target>): link the library, warnings and (for tests) assertions into one of our targets.
function(cfddem_target target)
  target_link_libraries(${target} PRIVATE cfddem::cfddem cfddem_warnings)
endfunction()
