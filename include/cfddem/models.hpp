// SPDX-License-Identifier: MIT
/// @file models.hpp  Umbrella: every fluid-particle interaction model (drag, lift, other forces,
/// void fraction and averaging, smoothing).
#pragma once

#include <cfddem/models/drag/drag.hpp>
#include <cfddem/models/force/force.hpp>
#include <cfddem/models/lift/lift.hpp>
#include <cfddem/models/smoothing/smoothing.hpp>
#include <cfddem/models/void_fraction/void_fraction.hpp>
