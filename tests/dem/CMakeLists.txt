# SPDX-License-Identifier: MIT
# DEM tests. Shared by DEM-core (contact_* rolling_* walls_* engine_* particle_set_* integrate_* energy_*)
# and DEM-infra (neighbor_* insert_* bed_*): each appends only its own lines.
cfddem_add_test(dem_neighbor_list_test neighbor_list_test.cpp)
cfddem_add_test(dem_insert_random_test insert_random_test.cpp)
cfddem_add_test(dem_contact_restitution_test contact_restitution_test.cpp)
cfddem_add_test(dem_bed_settle_test bed_settle_test.cpp)
cfddem_add_test(dem_contact_friction_test contact_friction_test.cpp)
cfddem_add_test(dem_rolling_test rolling_test.cpp)
cfddem_add_test(dem_engine_test engine_test.cpp)
cfddem_add_test(dem_energy_test energy_test.cpp)
cfddem_add_test(dem_particle_set_test particle_set_test.cpp)
cfddem_add_test(dem_walls_test walls_test.cpp)
cfddem_add_test(dem_pair_lanes_test pair_lanes_test.cpp)
cfddem_add_test(dem_time_step_limits_test time_step_limits_test.cpp)
cfddem_add_test(dem_bed_stability_test bed_stability_test.cpp)
cfddem_add_test(dem_frozen_bed_test frozen_bed_test.cpp)
cfddem_add_test(dem_breakdown_test breakdown_test.cpp)
cfddem_add_test(dem_sleep_test sleep_test.cpp)
cfddem_add_test(dem_size_distribution_test size_distribution_test.cpp)
cfddem_add_test(dem_feeder_test feeder_test.cpp)
# The LIGGGHTS set-up commands (string building only: always built).
cfddem_add_test(dem_liggghts_scene_commands_test liggghts_scene_commands_test.cpp)
# dem::Liggghts (only with cfddem::liggghts, i.e. LIGGGHTS and MPI installed): serial, then 2 ranks.
if(TARGET cfddem::liggghts)
  cfddem_add_test(dem_liggghts_test liggghts_test.cpp)
  target_link_libraries(dem_liggghts_test PRIVATE cfddem::liggghts)
  # one thread for the fluid side of the coupled case: on its 4-cell column the idle OpenMP threads'
  # spinning cost 40x the run time on a loaded machine
  set_tests_properties(dem_liggghts_test PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
endif()
if(TARGET cfddem::liggghts AND MPIEXEC_EXECUTABLE)
  add_executable(dem_liggghts_mpi_test liggghts_mpi_test.cpp)
  cfddem_target(dem_liggghts_mpi_test)
  target_link_libraries(dem_liggghts_mpi_test PRIVATE cfddem::liggghts Catch2::Catch2)
  if(CFDDEM_TEST_ASSERTS)
    target_compile_definitions(dem_liggghts_mpi_test PRIVATE CFDDEM_ENABLE_ASSERTS)
  endif()
  add_test(NAME dem_liggghts_mpi_test
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS} $<TARGET_FILE:dem_liggghts_mpi_test>)
  # Open MPI: allowed as root (CI runs as root), two ranks even on one core, no core binding and no
  # busy polling (on a shared machine a co-running job otherwise slows 2 ranks 2-30x)
  set_tests_properties(dem_liggghts_mpi_test PROPERTIES PROCESSORS 2 ENVIRONMENT
    "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_hwloc_base_binding_policy=none;OMPI_MCA_mpi_yield_when_idle=1")
endif()
