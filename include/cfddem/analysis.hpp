// SPDX-License-Identifier: MIT
/// @file analysis.hpp  Umbrella of the analysis layer: friction factor, Richardson extrapolation and
/// GCI, steady-state detection, the continuation start of steady-state runs, bed shape measures,
/// packed and fluidised bed correlations.
#pragma once

#include <cfddem/analysis/bed_profile.hpp>
#include <cfddem/analysis/continuation_start.hpp>
#include <cfddem/analysis/friction_factor.hpp>
#include <cfddem/analysis/packed_bed.hpp>
#include <cfddem/analysis/richardson.hpp>
#include <cfddem/analysis/steady_state.hpp>
