// SPDX-License-Identifier: MIT
// core/version.hpp holds the project version of the top-level CMakeLists.txt (written into every
// checkpoint header, docs/checkpoint.md): the build passes PROJECT_VERSION in for comparison.
#include <cfddem/core/version.hpp>

#include <catch2/catch.hpp>

#include <string>

TEST_CASE("library_version is the CMake project version", "[core][version]") {
  CHECK(std::string(cfddem::library_version) == CFDDEM_PROJECT_VERSION);
}
