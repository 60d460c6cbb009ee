# SPDX-License-Identifier: MIT
# packed_bed: the fixed-bed (Ergun) and fluidisation validations (docs/packed_bed.md). Needs
# nlohmann-json (Debian nlohmann-json3-dev); without it the example is skipped.
find_package(nlohmann_json CONFIG QUIET)
if(nlohmann_json_FOUND)
  add_executable(packed_bed packed_bed.cpp)
  cfddem_target(packed_bed)
  target_link_libraries(packed_bed PRIVATE nlohmann_json::nlohmann_json)
else()
  message(STATUS "packed_bed: nlohmann_json not found, example skipped (bash scripts/install-deps.sh)")
endif()
