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
                             "every model must satisfy cfddem::drag::DragLaw or cfddem::force::ForceLaw")
