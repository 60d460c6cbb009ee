# SPDX-License-Identifier: MIT
# One translation unit per public header, each including only that header: proves every header
# stands alone (includes what it uses). Built as part of the default build.
file(GLOB_RECURSE cfddem_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/cfddem/*.hpp)
set(tus)
foreach(h IN LISTS cfddem_headers)
  string(MAKE_C_IDENTIFIER ${h} id)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/tu/${id}.cpp)
  file(CONFIGURE OUTPUT ${tu} CONTENT "#include <${h}>\n#include <${h}>  // include guard check\n")
  list(APPEND tus ${tu})
endforeach()
add_library(cfddem_header_check STATIC ${tus})
cfddem_target(cfddem_header_check)
