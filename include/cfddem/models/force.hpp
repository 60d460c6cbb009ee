// SPDX-License-Identifier: MIT
/// @file force.hpp  Umbrella: explicit force laws other than drag and lift.
#pragma once

#include <cfddem/models/force/basset.hpp>
#include <cfddem/models/force/buoyancy.hpp>
#include <cfddem/models/force/concepts.hpp>
#include <cfddem/models/force/pressure_gradient.hpp>
#include <cfddem/models/force/virtual_mass.hpp>
#include <cfddem/models/force/viscous.hpp>
