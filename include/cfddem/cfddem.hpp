// SPDX-License-Identifier: MIT
/// @file cfddem.hpp  Umbrella of the whole library. Including single layers (cfddem/dem.hpp,
/// cfddem/fluid.hpp, ...) compiles faster; this is for quick starts.
#pragma once

#include <cfddem/analysis.hpp>
#include <cfddem/core.hpp>
#include <cfddem/coupling.hpp>
#include <cfddem/dem.hpp>
#include <cfddem/fluid.hpp>
#include <cfddem/geometry.hpp>
#include <cfddem/io.hpp>
#include <cfddem/models.hpp>
