// SPDX-License-Identifier: MIT
/// @file named_array.hpp  A named array of doubles over particles or cells, the unit of output the
/// VTK and CSV writers share (docs/output.md), so both files of a frame hold the same data.
#pragma once

#include <cfddem/core/types.hpp>

#include <string>
#include <utility>
#include <vector>

namespace cfddem::io {

/// A named array of doubles over points or cells: `components` values per tuple, tuple after tuple.
/// In VTK it becomes one DataArray; in CSV one column (scalars) or three, name_x, name_y, name_z.
struct NamedArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
  [[nodiscard]] Index tuples() const noexcept {
    return components > 0 ? static_cast<Index>(values.size()) / components : 0;
  }
  [[nodiscard]] static NamedArray scalar(std::string name, const ScalarField& f) {
    return NamedArray{std::move(name), 1, std::vector<double>(f.data(), f.data() + f.size())};
  }
  [[nodiscard]] static NamedArray vector(std::string name, const Vec3Field& f) {
    return NamedArray{std::move(name), 3, std::vector<double>(f.data(), f.data() + f.size())};
  }
  /// The CSV column names: name for a scalar, name_x, name_y, name_z for a vector, name_0 ... else.
  [[nodiscard]] std::vector<std::string> columns() const {
    if (components == 1) return {name};
    if (components == 3) return {name + "_x", name + "_y", name + "_z"};
    std::vector<std::string> c;
    for (int k = 0; k < components; ++k) c.push_back(name + "_" + std::to_string(k));
    return c;
  }
};

}  // namespace cfddem::io
