// SPDX-License-Identifier: MIT
/// @file core.hpp  Umbrella header of the core layer.
#pragma once

#include <cfddem/core/arithmetic.hpp>
#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/core/constants.hpp>
#include <cfddem/core/error.hpp>
#include <cfddem/core/gravity.hpp>
#include <cfddem/core/material.hpp>
#include <cfddem/core/time_step.hpp>
#include <cfddem/core/type_list.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/core/version.hpp>
