# SPDX-License-Identifier: MIT
# Run-time-versus-error study of the settling sphere (plain program, prints a table).
add_executable(coupling_runtime_vs_error runtime_vs_error.cpp)
cfddem_target(coupling_runtime_vs_error)
target_include_directories(coupling_runtime_vs_error PRIVATE ${PROJECT_SOURCE_DIR}/tests/coupling)
