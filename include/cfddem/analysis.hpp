// SPDX-License-Identifier: MIT
/// @file analysis.hpp  Umbrella of the analysis layer: friction factor, Richardson extrapolation and
/// GCI, steady-state detection.
#pragma once

#include <cfddem/analysis/friction_factor.hpp>
#include <cfddem/analysis/richardson.hpp>
#include <cfddem/analysis/steady_state.hpp>
