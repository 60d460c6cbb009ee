// SPDX-License-Identifier: MIT
#include <cfddem/core/error.hpp>
#include <cfddem/core/validate.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace cfddem;

TEST_CASE("require_in_range names owner, field, value, unit and range", "[core][validate]") {
  REQUIRE_NOTHROW(require_in_range("Drag::Params", "eps_min", 0.1, "", 0.0, Bound::open, 1.0, Bound::open));
  REQUIRE_THROWS_AS(require_in_range("Drag::Params", "eps_min", 1.0, "", 0.0, Bound::open, 1.0, Bound::open),
                    InvalidArgument);
  REQUIRE_THROWS_WITH(
      require_in_range("Drag::Params", "eps_min", 1.5, "", 0.0, Bound::open, 1.0, Bound::open, "use a value below 1"),
      "Drag::Params: eps_min = 1.5 out of range (0, 1); use a value below 1");
  REQUIRE_THROWS_WITH(require_positive("Material", "density", -2500.0, "kg/m^3"),
                      "Material: density = -2500 kg/m^3 out of range (0, inf)");
  REQUIRE_THROWS_WITH(require_non_negative("Contact", "friction", -0.1, ""),
                      "Contact: friction = -0.1 out of range [0, inf)");
}

TEST_CASE("closed and open bounds, NaN and infinity", "[core][validate]") {
  REQUIRE_NOTHROW(require_in_range("o", "f", 1.0, "", 0.0, Bound::open, 1.0, Bound::closed));
  REQUIRE_THROWS(require_in_range("o", "f", 0.0, "", 0.0, Bound::open, 1.0, Bound::closed));
  REQUIRE_NOTHROW(require_non_negative("o", "f", 0.0, "m"));
  REQUIRE_THROWS(require_positive("o", "f", 0.0, "m"));
  REQUIRE_THROWS(require_positive("o", "f", std::numeric_limits<double>::quiet_NaN(), "m"));
  REQUIRE_THROWS(require_positive("o", "f", std::numeric_limits<double>::infinity(), "m"));
  REQUIRE_THROWS_WITH(require(false, "Box", "lo must be below hi"), "Box: lo must be below hi");
}

TEST_CASE("InvalidArgument is a std::invalid_argument, NumericalError a std::runtime_error", "[core][error]") {
  STATIC_REQUIRE(std::is_base_of_v<std::invalid_argument, InvalidArgument>);
  STATIC_REQUIRE(std::is_base_of_v<std::runtime_error, NumericalError>);
}
