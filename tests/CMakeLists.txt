# SPDX-License-Identifier: MIT
# Unit tests: one executable per test file, mirroring include/cfddem/.
find_package(Catch2 2.13 REQUIRED)

option(CFDDEM_TEST_ASSERTS "Turn CFDDEM_ASSERT on in the tests even in optimised builds" OFF)

add_library(cfddem_catch_main STATIC catch_main.cpp)
target_link_libraries(cfddem_catch_main PUBLIC Catch2::Catch2)

# cfddem_add_test(<name> <source>...): a Catch2 test executable registered with ctest.
function(cfddem_add_test name)
  add_executable(${name} ${ARGN})
  cfddem_target(${name})
  target_link_libraries(${name} PRIVATE cfddem_catch_main)
  if(CFDDEM_TEST_ASSERTS)
    target_compile_definitions(${name} PRIVATE CFDDEM_ENABLE_ASSERTS)
  endif()
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# Every area that has tests adds them in its own CMakeLists.txt.
foreach(area core geometry dem fluid models coupling io analysis headers packaging compile_fail docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
