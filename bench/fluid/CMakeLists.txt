# SPDX-License-Identifier: MIT
add_executable(fluid_bench piso_bench.cpp)
cfddem_target(fluid_bench)
target_link_libraries(fluid_bench PRIVATE benchmark::benchmark_main)
add_executable(collocated_criterion collocated_criterion.cpp)
cfddem_target(collocated_criterion)
