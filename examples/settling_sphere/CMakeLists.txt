# SPDX-License-Identifier: MIT
# settling_sphere needs CLI11 and nlohmann-json (Debian: libcli11-dev nlohmann-json3-dev, installed by
# scripts/install-deps.sh); without them the example is skipped so configure still succeeds.
find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json CONFIG QUIET)
if(CLI11_FOUND AND nlohmann_json_FOUND)
  add_executable(settling_sphere settling_sphere.cpp)
  cfddem_target(settling_sphere)
  target_link_libraries(settling_sphere PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
  if(TARGET cfddem::liggghts)  # --dem liggghts
    target_link_libraries(settling_sphere PRIVATE cfddem::liggghts)
    target_compile_definitions(settling_sphere PRIVATE CFDDEM_WITH_LIGGGHTS)
    if(CFDDEM_BUILD_TESTS)  # a short one-way fall through dem::Liggghts (about 3 s)
      add_test(NAME example_settling_sphere_liggghts
               COMMAND settling_sphere --out ${CMAKE_CURRENT_BINARY_DIR}/test_liggghts --dem liggghts
                       fall_height=0.1 two_way=false drag_table=false plot=false)
    endif()
  endif()
else()
  message(STATUS "settling_sphere: CLI11 or nlohmann_json not found, example skipped (bash scripts/install-deps.sh)")
endif()
if(CLI11_FOUND AND nlohmann_json_FOUND AND CFDDEM_BUILD_TESTS)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  if(Python3_FOUND)
    # --checkpoint-every / --restart (docs/checkpoint.md): a 1 cm fall restarted from its last
    # checkpoint gives the uninterrupted run's fall time exactly; another configuration is refused.
    add_test(NAME example_settling_sphere_restart
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py $<TARGET_FILE:settling_sphere>
                     ${CMAKE_CURRENT_BINARY_DIR}/restart_check)
    # The headline plot's data (fall-time error against d/dx, both variants) and the three plots.
    add_test(NAME example_settling_sphere_plots
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_plots.py $<TARGET_FILE:settling_sphere>
                     ${CMAKE_CURRENT_BINARY_DIR}/plots_check)
  endif()
endif()
