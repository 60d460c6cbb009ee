// SPDX-License-Identifier: MIT
/// @file fluid.hpp  Umbrella header of the fluid layer.
#pragma once

#include <cfddem/fluid/boundary.hpp>
#include <cfddem/fluid/cartesian/collocated_piso.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/fluid/cartesian/pressure_solver.hpp>
#include <cfddem/fluid/concepts.hpp>
#include <cfddem/fluid/grid.hpp>
#include <cfddem/fluid/inlet_profile.hpp>
#include <cfddem/fluid/inlet_schedule.hpp>
#include <cfddem/fluid/prescribed.hpp>
#include <cfddem/fluid/quiescent.hpp>
