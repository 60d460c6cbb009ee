cfddem_add_test(io_progress_test progress_test.cpp)
cfddem_add_test(io_particles_io_test particles_io_test.cpp)
target_compile_definitions(io_particles_io_test PRIVATE CFDDEM_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
cfddem_add_test(io_load_bed_test load_bed_test.cpp)
