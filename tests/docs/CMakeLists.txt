# SPDX-License-Identifier: MIT
# The code shown in README.md is the compiled example examples/minimal/minimal.cpp, verbatim.
add_test(NAME docs_readme_example_matches
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/minimal/minimal.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_example_check.cmake)

# docs/ARCHITECTURE.md's composition snippet is compiled and run here, and its quoted error
# messages are the ones the program gets.
add_executable(docs_architecture_snippet architecture_snippet.cpp)
cfddem_target(docs_architecture_snippet)
add_test(NAME docs_architecture_snippet
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/ARCHITECTURE.md
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/architecture_snippet.cpp
                 -DPROGRAM=$<TARGET_FILE:docs_architecture_snippet>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture_snippet_check.cmake)
