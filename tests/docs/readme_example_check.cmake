# Fails unless the README contains the minimal example's source verbatim (inside a ```cpp block).
file(READ ${README} readme)
file(READ ${EXAMPLE} example)
string(FIND "${readme}" "```cpp\n${example}```" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "README.md does not show examples/minimal/minimal.cpp verbatim in a ```cpp block; "
                      "copy the file into the README (the README's example must be the compiled one)")
endif()
message(STATUS "README example matches ${EXAMPLE}")
