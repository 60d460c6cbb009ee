# SPDX-License-Identifier: MIT
# Run-time-versus-error study of the settling sphere (plain program, prints a table).
add_executable(coupling_runtime_vs_error runtime_vs_error.cpp)
cfddem_target(coupling_runtime_vs_error)
target_include_directories(coupling_runtime_vs_error PRIVATE ${PROJECT_SOURCE_DIR}/tests/coupling ${PROJECT_SOURCE_DIR}/bench)
# Per-part time of the coupled duct-cavity step beside the same scene's DEM alone and fluid alone.
find_package(nlohmann_json CONFIG QUIET)
if(nlohmann_json_FOUND)
  add_executable(duct_cavity_parts duct_cavity_parts.cpp)
  cfddem_target(duct_cavity_parts)
  target_link_libraries(duct_cavity_parts PRIVATE nlohmann_json::nlohmann_json)
  if(TARGET cfddem::liggghts)  # --liggghts: the DEM anchor in the same run
    target_link_libraries(duct_cavity_parts PRIVATE cfddem::liggghts)
    target_compile_definitions(duct_cavity_parts PRIVATE CFDDEM_PARTS_LIGGGHTS=1)
  endif()
endif()
# Cost of the coupler's breakdown checks against the coupled step (docs/stability.md).
add_executable(checks_cost_bench checks_cost_bench.cpp)
cfddem_target(checks_cost_bench)
target_include_directories(checks_cost_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/coupling)
target_link_libraries(checks_cost_bench PRIVATE benchmark::benchmark)
# What a coupled step costs with and without smoothing, and with a fluid at rest (docs/performance.md).
add_executable(pay_only_bench pay_only_bench.cpp)
cfddem_target(pay_only_bench)
target_include_directories(pay_only_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/coupling)
target_link_libraries(pay_only_bench PRIVATE benchmark::benchmark)
