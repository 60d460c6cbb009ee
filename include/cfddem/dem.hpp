// SPDX-License-Identifier: MIT
/// @file dem.hpp  Umbrella of the DEM layer: particles, materials, contact and rolling laws, walls,
/// integrator, neighbour search, insertion and deletion, the Engine and the FrozenBed.
#pragma once

#include <cfddem/dem/concepts.hpp>
#include <cfddem/dem/contact/hertz_mindlin.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/dem/frozen_bed.hpp>
#include <cfddem/dem/engine_params.hpp>
#include <cfddem/dem/insert/bed_fill.hpp>
#include <cfddem/dem/insert/feeder.hpp>
#include <cfddem/dem/insert/random_insertion.hpp>
#include <cfddem/dem/insert/size_distribution.hpp>
#include <cfddem/dem/integrate/velocity_verlet.hpp>
#include <cfddem/dem/material_table.hpp>
#include <cfddem/dem/neighbor.hpp>
#include <cfddem/dem/particle_set.hpp>
#include <cfddem/dem/rolling/cdt.hpp>
#include <cfddem/dem/rolling/epsd.hpp>
#include <cfddem/dem/rolling/none.hpp>
#include <cfddem/dem/state_checks.hpp>
#include <cfddem/dem/time_step_limits.hpp>
#include <cfddem/dem/walls/wall_set.hpp>
