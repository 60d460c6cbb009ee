// SPDX-License-Identifier: MIT
/// @file lift.hpp  Umbrella: the LiftLaw concept and every lift law.
#pragma once

#include <cfddem/models/lift/concepts.hpp>
#include <cfddem/models/lift/magnus.hpp>
#include <cfddem/models/lift/mei.hpp>
#include <cfddem/models/lift/saffman_mei.hpp>
