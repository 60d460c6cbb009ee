# SPDX-License-Identifier: MIT
# Example programs; each lives in its own folder with its own CMakeLists.txt.
foreach(ex minimal dem_fill duct_flow settling_sphere duct_cavity packed_bed)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ex}/CMakeLists.txt)
    add_subdirectory(${ex})
  endif()
endforeach()
