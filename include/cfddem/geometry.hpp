// SPDX-License-Identifier: MIT
/// @file geometry.hpp  Umbrella header of the geometry layer.
#pragma once

#include <cfddem/geometry/box.hpp>
#include <cfddem/geometry/duct_cavity.hpp>
#include <cfddem/geometry/plane.hpp>
#include <cfddem/geometry/scene.hpp>
