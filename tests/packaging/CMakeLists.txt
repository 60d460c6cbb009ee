# SPDX-License-Identifier: MIT
# Packaging tests: install cfddem into a scratch prefix and build the README's minimal example from
# an outside project, once through find_package(cfddem) and once through add_subdirectory; and a
# user's project with its own drag law and fluid in cfddem's ForceSet and Coupler (own_models_consumer).
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(example ${PROJECT_SOURCE_DIR}/examples/minimal/minimal.cpp)

add_test(NAME packaging_install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
set_tests_properties(packaging_install PROPERTIES FIXTURES_SETUP cfddem_installed)

add_test(NAME packaging_find_package
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
                 ${CMAKE_CURRENT_SOURCE_DIR}/find_package_consumer
                 ${CMAKE_CURRENT_BINARY_DIR}/find_package_consumer
                 --build-generator ${CMAKE_GENERATOR}
                 --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                                 -DCFDDEM_EXAMPLE=${example} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 --test-command consumer)
set_tests_properties(packaging_find_package PROPERTIES FIXTURES_REQUIRED cfddem_installed)

add_test(NAME packaging_own_models
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
                 ${CMAKE_CURRENT_SOURCE_DIR}/own_models_consumer
                 ${CMAKE_CURRENT_BINARY_DIR}/own_models_consumer
                 --build-generator ${CMAKE_GENERATOR}
                 --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 --test-command own_models)
set_tests_properties(packaging_own_models PROPERTIES FIXTURES_REQUIRED cfddem_installed)

add_test(NAME packaging_add_subdirectory
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
                 ${CMAKE_CURRENT_SOURCE_DIR}/add_subdirectory_consumer
                 ${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory_consumer
                 --build-generator ${CMAKE_GENERATOR}
                 --build-options -DCFDDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release
                                 -DCFDDEM_EXAMPLE=${example} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 --test-command consumer)

# cfddem::liggghts from the installed package (only where this build has it: LIGGGHTS and MPI found)
if(TARGET cfddem::liggghts)
  add_test(NAME packaging_liggghts
           COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
                   ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_consumer
                   ${CMAKE_CURRENT_BINARY_DIR}/liggghts_consumer
                   --build-generator ${CMAKE_GENERATOR}
                   --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                                   -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                   --test-command liggghts_consumer)
  set_tests_properties(packaging_liggghts PROPERTIES FIXTURES_REQUIRED cfddem_installed)
endif()
