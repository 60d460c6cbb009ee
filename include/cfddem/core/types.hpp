// SPDX-License-Identifier: MIT
/// @file types.hpp  Eigen aliases and index type used across cfddem.
#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace cfddem {

/// A 3-vector in SI units (position m, velocity m/s, force N, ...).
using Vec3 = Eigen::Vector3d;
/// Integer 3-vector (cell indices).
using Vec3i = Eigen::Vector3i;
/// Per-particle (or per-cell) vector field: one column per entity. Each entity's three components
/// are contiguous because every kernel (pair forces, interpolation) reads all three together;
/// the field itself is a separate array (structure of arrays across fields).
using Vec3Field = Eigen::Matrix<double, 3, Eigen::Dynamic>;
/// Per-particle (or per-cell) scalar field.
using ScalarField = Eigen::VectorXd;
/// Signed index type used for particles and cells throughout.
using Index = Eigen::Index;

/// Cross product a x b. Written out here so that the force laws need only <Eigen/Core>: the
/// MatrixBase::cross of <Eigen/Geometry> (about 0.5 s of compile time in every translation unit) computes the
/// same three differences in the same order, so the results are bit-identical.
[[nodiscard]] inline Vec3 cross(const Vec3& a, const Vec3& b) noexcept {
  return Vec3(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0));
}

}  // namespace cfddem
