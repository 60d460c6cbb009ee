// SPDX-License-Identifier: MIT
/// @file validate.hpp  Parameter validation helpers: each failure names the owner, the field, the
/// value with its unit, the allowed range and (optionally) a remedy.
///
/// Message form: "<owner>: <field> = <value> <unit> out of range <range>; <remedy>"
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <string_view>

namespace cfddem {

/// Whether an end point of a range is included.
enum class Bound { open, closed };

namespace detail {
inline std::string format_value(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}
/// "(x, y, z)" with format_value's digits; the caller appends the unit.
inline std::string format_vec(const Vec3& v) {
  return "(" + format_value(v[0]) + ", " + format_value(v[1]) + ", " + format_value(v[2]) + ")";
}
inline std::string format_range(double lo, Bound lo_b, double hi, Bound hi_b) {
  std::string r = lo_b == Bound::closed ? "[" : "(";
  r += std::isinf(lo) ? "-inf" : format_value(lo);
  r += ", ";
  r += std::isinf(hi) ? "inf" : format_value(hi);
  r += hi_b == Bound::closed ? "]" : ")";
  return r;
}
}  // namespace detail

/// Throws InvalidArgument unless lo (<|<=) value (<|<=) hi. NaN is always rejected.
inline void require_in_range(std::string_view owner, std::string_view field, double value, std::string_view unit,
                             double lo, Bound lo_b, double hi, Bound hi_b, std::string_view remedy = {}) {
  const bool lo_ok = lo_b == Bound::closed ? value >= lo : value > lo;
  const bool hi_ok = hi_b == Bound::closed ? value <= hi : value < hi;
  if (lo_ok && hi_ok) return;  // NaN fails both comparisons
  std::string msg;
  msg.append(owner).append(": ").append(field).append(" = ").append(detail::format_value(value));
  if (!unit.empty()) msg.append(" ").append(unit);
  msg.append(" out of range ").append(detail::format_range(lo, lo_b, hi, hi_b));
  if (!remedy.empty()) msg.append("; ").append(remedy);
  throw InvalidArgument(msg);
}

/// value > 0 (and finite).
inline void require_positive(std::string_view owner, std::string_view field, double value, std::string_view unit,
                             std::string_view remedy = {}) {
  require_in_range(owner, field, value, unit, 0.0, Bound::open, INFINITY, Bound::open, remedy);
}

/// value >= 0 (and finite).
inline void require_non_negative(std::string_view owner, std::string_view field, double value,
                                 std::string_view unit, std::string_view remedy = {}) {
  require_in_range(owner, field, value, unit, 0.0, Bound::closed, INFINITY, Bound::open, remedy);
}

/// Throws InvalidArgument with "<owner>: <message>" unless condition holds; for checks that are not
/// a simple range (for example lo < hi of a box).
inline void require(bool condition, std::string_view owner, std::string_view message) {
  if (condition) return;
  std::string msg;
  msg.append(owner).append(": ").append(message);
  throw InvalidArgument(msg);
}

}  // namespace cfddem
