// SPDX-License-Identifier: MIT
/// @file force_sets.hpp  Named force sets for common scenes, so a first program need not spell out the model list.
#pragma once

#include <cfddem/coupling/force_set.hpp>
#include <cfddem/models/drag/koch_hill_ladd.hpp>
#include <cfddem/models/drag/schiller_naumann.hpp>
#include <cfddem/models/force/buoyancy.hpp>
#include <cfddem/models/force/pressure_gradient.hpp>
#include <cfddem/models/force/virtual_mass.hpp>
#include <cfddem/models/lift/mei.hpp>

namespace cfddem::coupling {

/// Drag only: the cheapest two-way coupled set.
template <class Drag>
using DragOnly = ForceSet<Drag>;

/// The duct-cavity study's models (shared/scenes/duct-cavity.md, "Coupling models"), model A with a
/// pressure that carries the hydrostatic head: Koch-Hill-Ladd drag, Mei (Loth-Dorgan) lift with the
/// second-order terms, pressure gradient, virtual mass. The study's viscous force is not listed: the
/// FluidSolver concept has no viscous-stress query yet, and the Coupler rejects force::Viscous.
using DuctCavityForces =
    ForceSet<drag::KochHillLadd, lift::LothDorganSecondOrder, force::PressureGradient<true>, force::VirtualMass>;

/// A sphere settling in still fluid whose pressure has no hydrostatic head (fluid::Quiescent):
/// drag, Archimedes buoyancy, virtual mass.
template <class Drag = drag::SchillerNaumann>
using SettlingForces = ForceSet<Drag, force::Buoyancy, force::VirtualMass>;

}  // namespace cfddem::coupling
