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

}  // namespace cfddem
