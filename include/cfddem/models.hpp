// SPDX-License-Identifier: MIT
/// @file models.hpp  Umbrella: every fluid-particle interaction model (drag, lift, other forces,
/// void fraction and averaging, smoothing).
#pragma once

#include <cfddem/models/drag.hpp>
#include <cfddem/models/force.hpp>
#include <cfddem/models/lift.hpp>
#include <cfddem/models/smoothing.hpp>
#include <cfddem/models/validity.hpp>
#include <cfddem/models/void_fraction.hpp>
