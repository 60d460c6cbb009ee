// SPDX-License-Identifier: MIT
/// @file smoothing.hpp  Umbrella: smoothing models.
#pragma once

#include <cfddem/models/smoothing/concepts.hpp>
#include <cfddem/models/smoothing/constant_diffusion.hpp>
#include <cfddem/models/smoothing/none.hpp>
#include <cfddem/models/smoothing/temporal_relaxation.hpp>
