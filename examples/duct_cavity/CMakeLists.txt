# SPDX-License-Identifier: MIT
# duct_cavity: the four-way coupled duct-cavity run (the main job). Needs nlohmann-json (Debian
# nlohmann-json3-dev, installed by scripts/install-deps.sh); without it the example is skipped.
find_package(nlohmann_json CONFIG QUIET)
if(nlohmann_json_FOUND)
  add_executable(duct_cavity duct_cavity.cpp)
  cfddem_target(duct_cavity)
  target_link_libraries(duct_cavity PRIVATE nlohmann_json::nlohmann_json)
  if(TARGET cfddem::liggghts)  # --dem liggghts: the dem::Liggghts couplers in their own translation unit
    target_sources(duct_cavity PRIVATE duct_cavity_liggghts.cpp)
    target_link_libraries(duct_cavity PRIVATE cfddem::liggghts)
    target_compile_definitions(duct_cavity PRIVATE CFDDEM_WITH_LIGGGHTS)
  endif()
else()
  message(STATUS "duct_cavity: nlohmann_json not found, example skipped (bash scripts/install-deps.sh)")
endif()
if(nlohmann_json_FOUND AND CFDDEM_BUILD_TESTS)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  if(Python3_FOUND)
    set(dc ${CMAKE_CURRENT_SOURCE_DIR})
    set(reduced "cells_per_dh=6 start=sudden smoothing=false threads=2 output_interval=0.1")
    # The whole program on a small bed with a rising flank behind the block (1,554 beads, 6 cells per
    # Dh, 0.2 s of sudden start): outputs complete and finite, no bead lost or outside, momentum
    # bookkeeping closed to round-off (stencil interpolation, no smoothing).
    # The frames (appended binary, and CSV) open in ParaView with the coupling arrays, when
    # pvpython is installed (Debian: apt-get install paraview); otherwise that check says it is skipped.
    set(pv_check "if command -v pvpython >/dev/null 2>&1; then pvpython ${PROJECT_SOURCE_DIR}/tests/io/check_paraview.py \
run_bed --point radius,velocity,id,type,force_drag,force_pressure_gradient,force_virtual_mass,force_lift,force_total \
--cell p,eps_f,Ksl,U,U_s,f_particles; else echo 'pvpython not found: ParaView check of the frames skipped'; fi")
    add_test(NAME example_duct_cavity_bed
             COMMAND sh -c "${Python3_EXECUTABLE} ${dc}/make_test_bed.py bed_test.csv && \
$<TARGET_FILE:duct_cavity> --out run_bed --bed bed_test.csv max_time=0.2 csv_frames=true ${reduced} 2>/dev/null && \
${Python3_EXECUTABLE} ${dc}/check_run.py run_bed && test -s run_bed/beads_0000.csv && test -s run_bed/fluid_0000.csv && \
${pv_check}"
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    # force_sampling=study (docs/coupling.md "Sampling per force model") on the same bed, 5 coupling
    # steps: outputs complete, and the momentum bookkeeping still closed to round-off (Koch-Hill-Ladd
    # keeps the stencil, which pairs with the spreading; the cell-sampled explicit forces are spread as
    # they were computed).
    add_test(NAME example_duct_cavity_study_sampling
             COMMAND sh -c "${Python3_EXECUTABLE} ${dc}/make_test_bed.py bed_ss.csv && \
$<TARGET_FILE:duct_cavity> --out run_ss --bed bed_ss.csv max_time=0.0215 force_sampling=study ${reduced} 2>/dev/null && \
${Python3_EXECUTABLE} ${dc}/check_run.py run_ss && grep -q '\"force_sampling\": \"study\"' run_ss/configuration.json"
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    # The fill path twice with the same seed: the same bed and the same summary (two threads).
    add_test(NAME example_duct_cavity_fill_repro
             COMMAND sh -c "for k in 1 2; do $<TARGET_FILE:duct_cavity> --out run_fill_$k particles=600 \
fill_rounds=1 fill_settle_time=0.1 max_time=0.1 ${reduced} 2>/dev/null || exit 1; done && \
${Python3_EXECUTABLE} ${dc}/check_run.py run_fill_1 --same-as run_fill_2 --allow-null-incline"
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    # The fill with the study's real bead sizes, uniform 1.25-1.55 mm (a DEM step of 4e-6 s for the
    # smallest beads' Rayleigh limit, the same coupling time 4.3e-3 s): the bed's diameters follow
    # the distribution.
    add_test(NAME example_duct_cavity_fill_uniform
             COMMAND sh -c "$<TARGET_FILE:duct_cavity> --out run_fill_uniform particles=600 fill_rounds=1 \
fill_settle_time=0.1 max_time=0.05 diameter_distribution=uniform dt_dem=4e-6 coupling_interval=1075 ${reduced} \
2>/dev/null && ${Python3_EXECUTABLE} ${dc}/check_run.py run_fill_uniform --allow-null-incline \
--uniform-diameters 1.25e-3 1.55e-3"
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    # The parametric driver on a tiny configuration (100 beads, 4 cells per Dh, 0.02 s per case):
    # nine case folders, the summary table with nine rows and the four plots; then --resume after
    # one case lost its summary and another's configuration changed (check_resume.py).
    set(param_args "particles=100 fill_rounds=1 fill_settle_time=0.05 cells_per_dh=4 max_time=0.02 output_interval=0 threads=2")
    add_test(NAME example_duct_cavity_parametric
             COMMAND sh -c "rm -rf run_param && $<TARGET_FILE:duct_cavity> --out run_param --run parametric ${param_args} \
2>/dev/null >/dev/null && ${Python3_EXECUTABLE} ${dc}/check_parametric.py run_param && \
${Python3_EXECUTABLE} ${dc}/check_resume.py $<TARGET_FILE:duct_cavity> run_param ${param_args}"
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    # Checkpoint and restart (docs/checkpoint.md): 6 coupling steps against 3 + --restart + 3 (byte-
    # identical end checkpoints), refused restarts (another grid, a damaged file), and SIGTERM in the
    # coupled loop (the step finished, the checkpoint written, exit 143, the checkpoint restarts).
    add_test(NAME example_duct_cavity_checkpoint
             COMMAND sh -c "${Python3_EXECUTABLE} ${dc}/make_test_bed.py bed_ck.csv && \
${Python3_EXECUTABLE} ${dc}/check_checkpoint.py $<TARGET_FILE:duct_cavity> bed_ck.csv run_ck ${reduced} plots=false smoothing=true"
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    # --dem liggghts (docs/liggghts.md) on the bed test's bed, the study's parametric case Re 1000, chi 2.5
    # (e = 0.69: the validation configuration's e = 0.05 is outside LIGGGHTS' 0.05 < e <= 1), 0.05 s,
    # under mpirun -np 2 (the Open MPI settings of dem_liggghts_mpi_test), one OpenMP thread on rank 0:
    # outputs complete (no checkpoint), then against dem::Engine with LIGGGHTS' law on the same case.
    if(TARGET cfddem::liggghts AND MPIEXEC_EXECUTABLE)
      set(lg_case "--run re=1000,chi=2.5 --bed bed_lg.csv max_time=0.05 ${reduced} threads=1")
      add_test(NAME example_duct_cavity_liggghts
               COMMAND sh -c "${Python3_EXECUTABLE} ${dc}/make_test_bed.py bed_lg.csv && \
${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS} $<TARGET_FILE:duct_cavity> --dem liggghts --out run_lg ${lg_case} \
2>/dev/null >/dev/null && ${Python3_EXECUTABLE} ${dc}/check_run.py run_lg --dem liggghts && \
$<TARGET_FILE:duct_cavity> --dem engine --out run_lg_engine ${lg_case} contact_law=liggghts 2>/dev/null >/dev/null && \
${Python3_EXECUTABLE} ${dc}/check_run.py run_lg_engine && ${Python3_EXECUTABLE} ${dc}/check_dem_compare.py run_lg run_lg_engine && \
{ ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS} $<TARGET_FILE:duct_cavity> --dem liggghts --out run_lg_error \
${lg_case} dt_dem=7e-6 coupling_interval=614 >/dev/null 2>&1; test $? -ne 0; }"
               WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      # (the last run fails on rank 0 while rank 1 serves LIGGGHTS: it must end, not hang; TIMEOUT)
      set_tests_properties(example_duct_cavity_liggghts PROPERTIES TIMEOUT 300 PROCESSORS 2 ENVIRONMENT
        "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_hwloc_base_binding_policy=none;OMPI_MCA_mpi_yield_when_idle=1")
    endif()
    # The stress sweeps' fast subset (bench/coupling/stability_map.py --quick, docs/stability.md): every
    # run bounded and finite or a reported breakdown, never unrefused garbage; the particle-flux
    # d eps/dt stable at one DEM step per fluid step for chi 1.05 and 10; the DEM step past its
    # limit refused.
    add_test(NAME stability_map_quick
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/coupling/stability_map.py
                     $<TARGET_FILE:duct_cavity> stability_quick --quick
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    add_test(NAME example_duct_cavity_bad_input
             COMMAND ${Python3_EXECUTABLE} ${dc}/check_bad_input.py $<TARGET_FILE:duct_cavity> bad_input
                     $<$<TARGET_EXISTS:cfddem::liggghts>:--with-liggghts>
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endif()
