# SPDX-License-Identifier: MIT
# Compile-fail tests: each source must fail to compile with a readable message (the regex), and the
# same source with -DCFDDEM_COMPILE_FAIL_CONTROL must compile, so the failure is the intended one.
# The compiler is called directly (-fsyntax-only), so these tests build nothing in the build tree.
get_target_property(_cfddem_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(_cfddem_cf_flags -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include)
foreach(dir IN LISTS _cfddem_eigen_inc)
  list(APPEND _cfddem_cf_flags -isystem ${dir})
endforeach()

# cfddem_add_compile_fail_test(<name> <source> <regex>)
function(cfddem_add_compile_fail_test name source regex)
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  add_test(NAME ${name} COMMAND ${CMAKE_CXX_COMPILER} ${_cfddem_cf_flags} ${src})
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
  add_test(NAME ${name}_control COMMAND ${CMAKE_CXX_COMPILER} ${_cfddem_cf_flags} -DCFDDEM_COMPILE_FAIL_CONTROL ${src})
endfunction()

cfddem_add_compile_fail_test(compile_fail_not_a_drag_law not_a_drag_law.cpp "DragLaw")
cfddem_add_compile_fail_test(compile_fail_buoyancy_twice buoyancy_twice.cpp "buoyancy counted twice")
cfddem_add_compile_fail_test(compile_fail_not_a_force_model not_a_force_model.cpp
                             "every model must satisfy cfddem::drag::DragLaw .* or cfddem::force::ForceLaw .*has neither beta\\(\\) nor force\\(\\)")
# Each model is checked against its own concept: the diagnostic names the requirement it misses.
cfddem_add_compile_fail_test(compile_fail_drag_law_not_noexcept drag_law_not_noexcept.cpp
                             "model_satisfies_DragLaw.*(is not .*noexcept|may throw an exception)")
cfddem_add_compile_fail_test(compile_fail_force_law_missing_name force_law_missing_name.cpp
                             "model_satisfies_ForceLaw.*(required expression .*M::name.* is invalid|M::name.* would be invalid)")
cfddem_add_compile_fail_test(compile_fail_two_drag_laws two_drag_laws.cpp "more than one drag law.*drag::Sum")
# The pressure a pressure-gradient force assumes against what the fluid's pressure holds.
cfddem_add_compile_fail_test(compile_fail_pressure_gradient_over_piso pressure_gradient_over_piso.cpp
                             "no buoyancy. Use force::PressureGradient<false> together with force::Buoyancy")
cfddem_add_compile_fail_test(compile_fail_pressure_gradient_over_quiescent pressure_gradient_over_quiescent.cpp
                             "already holds the buoyancy. Use force::PressureGradient<true> and no force::Buoyancy")
cfddem_add_compile_fail_test(compile_fail_pressure_meaning_undeclared pressure_meaning_undeclared.cpp
                             "does not declare what its pressure holds")
# An optional fluid query a force model needs and the fluid lacks is named.
cfddem_add_compile_fail_test(compile_fail_missing_fluid_query missing_fluid_query.cpp
                             "reads the vorticity .* but the fluid has no vorticity_at\\(x\\)")
# Checkpointing a composition with a part that cannot save its state names the part.
cfddem_add_compile_fail_test(compile_fail_checkpoint_part_without_state checkpoint_part_without_state.cpp
                             "the DEM engine has no save_state")
