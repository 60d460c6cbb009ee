# SPDX-License-Identifier: MIT
# One translation unit per public header, each including only that header: proves every header
# stands alone (includes what it uses). Built as part of the default build.
file(GLOB_RECURSE cfddem_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/cfddem/*.hpp)
# dem/liggghts.hpp needs LIGGGHTS and MPI: checked in its own library when cfddem::liggghts exists.
list(FILTER cfddem_headers EXCLUDE REGEX "^cfddem/dem/liggghts\\.hpp$")
set(tus)
foreach(h IN LISTS cfddem_headers)
  string(MAKE_C_IDENTIFIER ${h} id)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/tu/${id}.cpp)
  file(CONFIGURE OUTPUT ${tu} CONTENT "#include <${h}>\n#include <${h}>  // include guard check\n")
  list(APPEND tus ${tu})
endforeach()
add_library(cfddem_header_check STATIC ${tus})
cfddem_target(cfddem_header_check)
if(TARGET cfddem::liggghts)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/tu/cfddem_dem_liggghts_hpp.cpp)
  file(CONFIGURE OUTPUT ${tu} CONTENT "#include <cfddem/dem/liggghts.hpp>\n#include <cfddem/dem/liggghts.hpp>\n")
  add_library(cfddem_header_check_liggghts STATIC ${tu})
  cfddem_target(cfddem_header_check_liggghts)
  target_link_libraries(cfddem_header_check_liggghts PRIVATE cfddem::liggghts)
endif()
