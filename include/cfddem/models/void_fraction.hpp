// SPDX-License-Identifier: MIT
/// @file void_fraction.hpp  Umbrella: grid view, void-fraction models, stencils, averaging.
#pragma once

#include <cfddem/models/void_fraction/averaging.hpp>
#include <cfddem/models/void_fraction/cell_weights.hpp>
#include <cfddem/models/void_fraction/centre.hpp>
#include <cfddem/models/void_fraction/concepts.hpp>
#include <cfddem/models/void_fraction/divided.hpp>
#include <cfddem/models/void_fraction/gaussian.hpp>
#include <cfddem/models/void_fraction/structured_cells.hpp>
#include <cfddem/models/void_fraction/trilinear.hpp>
#include <cfddem/models/void_fraction/void_fraction_field.hpp>
