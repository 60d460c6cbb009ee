# SPDX-License-Identifier: MIT
# The code shown in README.md is the compiled example examples/minimal/minimal.cpp, verbatim.
add_test(NAME docs_readme_example_matches
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/minimal/minimal.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_example_check.cmake)
