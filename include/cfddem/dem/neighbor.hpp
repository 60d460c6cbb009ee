// SPDX-License-Identifier: MIT
/// @file neighbor.hpp  Umbrella of the neighbour search: cell list, Verlet list, wall list, contact histories.
#pragma once

#include <cfddem/dem/neighbor/cell_list.hpp>
#include <cfddem/dem/neighbor/contact_history.hpp>
#include <cfddem/dem/neighbor/row_balance.hpp>
#include <cfddem/dem/neighbor/verlet_list.hpp>
#include <cfddem/dem/neighbor/wall_list.hpp>
