cfddem_add_test(io_progress_test progress_test.cpp)
cfddem_add_test(io_particles_io_test particles_io_test.cpp)
target_compile_definitions(io_particles_io_test PRIVATE CFDDEM_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
cfddem_add_test(io_load_bed_test load_bed_test.cpp)
# The coupled frame in every format (keeps coupled_frames/ for the two checks after it).
cfddem_add_test(io_coupled_output_test coupled_output_test.cpp)
set_tests_properties(io_coupled_output_test PROPERTIES FIXTURES_SETUP coupled_frames)
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_FOUND)
  add_test(NAME io_vtk_decode_check
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_vtk_files.py coupled_frames)
  set_tests_properties(io_vtk_decode_check PROPERTIES FIXTURES_REQUIRED coupled_frames)
endif()
# ParaView's own readers on the same frames; skipped (exit 77) with a message when pvpython is absent
# (Debian: apt-get install paraview).
add_test(NAME io_paraview_load_test
         COMMAND sh -c "command -v pvpython >/dev/null 2>&1 || { echo 'io_paraview_load_test: pvpython not found, ParaView load test skipped (apt-get install paraview)'; exit 77; }; \
pvpython ${CMAKE_CURRENT_SOURCE_DIR}/check_paraview.py coupled_frames \
--point radius,velocity,omega,id,type,force_drag,force_pressure_gradient,force_virtual_mass,force_lift,force_total,u_f,eps_f,beta \
--cell solid,p,eps_f,Ksl,U,U_s,f_particles")
set_tests_properties(io_paraview_load_test PROPERTIES FIXTURES_REQUIRED coupled_frames SKIP_RETURN_CODE 77)

# Checkpoint and restart (docs/checkpoint.md): the bad-file cases, and the bitwise restart in new
# processes: per case a full run and a first half (fixtures), then the restarted second half, which
# compares its end state with the full run's byte by byte. Two threads, as the guarantee is per thread count.
cfddem_add_test(io_checkpoint_archive_test checkpoint_archive_test.cpp)
add_executable(io_checkpoint_restart checkpoint_restart.cpp)
cfddem_target(io_checkpoint_restart)
foreach(case dem dem_epsd dem_sleep piso piso_tvd collocated coupled)
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_restart)
  add_test(NAME io_checkpoint_restart_${case}_full COMMAND io_checkpoint_restart ${case} full ${_dir})
  add_test(NAME io_checkpoint_restart_${case}_first COMMAND io_checkpoint_restart ${case} first ${_dir})
  add_test(NAME io_checkpoint_restart_${case} COMMAND io_checkpoint_restart ${case} second ${_dir})
  set_tests_properties(io_checkpoint_restart_${case}_full io_checkpoint_restart_${case}_first PROPERTIES
                       FIXTURES_SETUP checkpoint_${case} ENVIRONMENT OMP_NUM_THREADS=2)
  set_tests_properties(io_checkpoint_restart_${case} PROPERTIES FIXTURES_REQUIRED checkpoint_${case}
                       ENVIRONMENT OMP_NUM_THREADS=2 PASS_REGULAR_EXPRESSION "bitwise identical")
endforeach()
