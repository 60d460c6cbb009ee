cfddem_add_test(io_progress_test progress_test.cpp)
cfddem_add_test(io_particles_io_test particles_io_test.cpp)
target_compile_definitions(io_particles_io_test PRIVATE CFDDEM_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")

# Checkpoint and restart (docs/checkpoint.md): the bad-file cases, and the bitwise restart in new
# processes: per case a full run and a first half (fixtures), then the restarted second half, which
# compares its end state with the full run's byte by byte. Two threads, as the guarantee is per thread count.
cfddem_add_test(io_checkpoint_archive_test checkpoint_archive_test.cpp)
add_executable(io_checkpoint_restart checkpoint_restart.cpp)
cfddem_target(io_checkpoint_restart)
foreach(case dem dem_epsd piso piso_tvd collocated coupled)
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_restart)
  add_test(NAME io_checkpoint_restart_${case}_full COMMAND io_checkpoint_restart ${case} full ${_dir})
  add_test(NAME io_checkpoint_restart_${case}_first COMMAND io_checkpoint_restart ${case} first ${_dir})
  add_test(NAME io_checkpoint_restart_${case} COMMAND io_checkpoint_restart ${case} second ${_dir})
  set_tests_properties(io_checkpoint_restart_${case}_full io_checkpoint_restart_${case}_first PROPERTIES
                       FIXTURES_SETUP checkpoint_${case} ENVIRONMENT OMP_NUM_THREADS=2)
  set_tests_properties(io_checkpoint_restart_${case} PROPERTIES FIXTURES_REQUIRED checkpoint_${case}
                       ENVIRONMENT OMP_NUM_THREADS=2 PASS_REGULAR_EXPRESSION "bitwise identical")
endforeach()
