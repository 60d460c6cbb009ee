# SPDX-License-Identifier: MIT
# DEM benchmarks. Shared by DEM-core (contact_kernel_bench, restitution_vs_dt) and DEM-infra
# (dem_throughput, neighbor_bench): each appends only its own lines.
# DEM-infra: throughput on the settled cavity bed (LIGGGHTS case B settings) and the neighbour rebuild.
add_executable(dem_throughput dem_throughput.cpp)
cfddem_target(dem_throughput)
target_compile_definitions(dem_throughput PRIVATE CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(neighbor_bench neighbor_bench.cpp)
cfddem_target(neighbor_bench)
target_link_libraries(neighbor_bench PRIVATE benchmark::benchmark)
target_compile_definitions(neighbor_bench PRIVATE CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# DEM-core: restitution versus time step for the damped-contact treatments (a table, not a timing).
add_executable(restitution_vs_dt restitution_vs_dt.cpp)
cfddem_target(restitution_vs_dt)
target_include_directories(restitution_vs_dt PRIVATE ${PROJECT_SOURCE_DIR}/bench)
# DEM-core: Google Benchmark of the pair contact kernel (contact evaluations per second).
add_executable(contact_kernel_bench contact_kernel_bench.cpp)
cfddem_target(contact_kernel_bench)
target_link_libraries(contact_kernel_bench PRIVATE benchmark::benchmark)
# dem::Liggghts: run time against the gather / scatter of the coupling exchange (1 or 2 ranks).
if(TARGET cfddem::liggghts)
  add_executable(liggghts_exchange liggghts_exchange.cpp)
  cfddem_target(liggghts_exchange)
  target_link_libraries(liggghts_exchange PRIVATE cfddem::liggghts)
endif()
