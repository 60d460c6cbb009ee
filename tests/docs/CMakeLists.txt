# SPDX-License-Identifier: MIT
# The code shown in README.md is the compiled example examples/minimal/minimal.cpp, verbatim.
add_test(NAME docs_readme_example_matches
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/minimal/minimal.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_example_check.cmake)

# Every ```cpp block of README.md and docs/*.md compiles (-fsyntax-only), fragments with the names
# their page declares in a <!-- snippet: ... --> comment.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
get_target_property(_cfddem_doc_eigen Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(_cfddem_doc_flags -I${PROJECT_SOURCE_DIR}/include)
foreach(dir IN LISTS _cfddem_doc_eigen)
  list(APPEND _cfddem_doc_flags -isystem ${dir})
endforeach()
if(CFDDEM_WITH_OPENMP)
  list(APPEND _cfddem_doc_flags -fopenmp)
endif()
add_test(NAME docs_snippets_compile
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_snippets.py ${CMAKE_CXX_COMPILER}
                 ${PROJECT_SOURCE_DIR} ${_cfddem_doc_flags})

# The error messages the docs quote are the ones the library throws.
cfddem_add_test(docs_quoted_messages_test quoted_messages_test.cpp)
target_compile_definitions(docs_quoted_messages_test PRIVATE CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# docs/ARCHITECTURE.md's composition snippet is compiled and run here, and its quoted error
# messages are the ones the program gets.
add_executable(docs_architecture_snippet architecture_snippet.cpp)
cfddem_target(docs_architecture_snippet)
add_test(NAME docs_architecture_snippet
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/ARCHITECTURE.md
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/architecture_snippet.cpp
                 -DPROGRAM=$<TARGET_FILE:docs_architecture_snippet>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture_snippet_check.cmake)
