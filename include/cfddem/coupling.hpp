// SPDX-License-Identifier: MIT
/// @file coupling.hpp  Umbrella of the coupling layer: force sets, per-model sampling, momentum coupling, transfers,
/// undisturbed-velocity corrections, time-step advice, the Coupler loop, run() and observers, and
/// the isolated-particle reference.
#pragma once

#include <cfddem/coupling/coupler.hpp>
#include <cfddem/coupling/finiteness_check.hpp>
#include <cfddem/coupling/fluid_sampling.hpp>
#include <cfddem/coupling/force_breakdown.hpp>
#include <cfddem/coupling/force_set.hpp>
#include <cfddem/coupling/force_sets.hpp>
#include <cfddem/coupling/isolated_particle.hpp>
#include <cfddem/coupling/momentum.hpp>
#include <cfddem/coupling/observer.hpp>
#include <cfddem/coupling/time_step_advice.hpp>
#include <cfddem/coupling/transfer.hpp>
#include <cfddem/coupling/undisturbed_velocity.hpp>
#include <cfddem/coupling/validity_counts.hpp>
