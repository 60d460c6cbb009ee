# SPDX-License-Identifier: MIT
# Model kernels over 1e5 particles and the ForceSet zero-cost comparison.
add_executable(models_bench models_bench.cpp)
cfddem_target(models_bench)
target_link_libraries(models_bench PRIVATE benchmark::benchmark)
