// SPDX-License-Identifier: MIT
/// @file force_sets.hpp  Named force sets for common scenes, so a first program need not spell out the model list.
#pragma once

#include <cfddem/coupling/fluid_sampling.hpp>
#include <cfddem/coupling/force_set.hpp>
#include <cfddem/models/drag/koch_hill_ladd.hpp>
#include <cfddem/models/drag/schiller_naumann.hpp>
#include <cfddem/models/force/buoyancy.hpp>
#include <cfddem/models/force/pressure_gradient.hpp>
#include <cfddem/models/force/viscous.hpp>
#include <cfddem/models/force/virtual_mass.hpp>
#include <cfddem/models/lift/mei.hpp>

namespace cfddem::coupling {

/// Drag only: the cheapest two-way coupled set (no buoyancy: for a gas, or a fluid whose pressure
/// the particles do not feel).
template <class Drag>
using DragOnly = ForceSet<Drag>;

/// The duct-cavity study's models (docs/validation.md, "The study's set-up"; CFDEMcoupling names
/// KochHillDrag, gradPForce, viscForce, MeiLift with the second-order terms, virtualMassForce), for
/// a fluid that carries no gravity (fluid::Piso, fluid::CollocatedPiso: the pressure is dynamic):
/// PressureGradient<false> plus Buoyancy for the hydrostatic part. force::Viscous reads the fluid's
/// viscous_stress_divergence_at(x) (fluid::ViscousStressQuery; both PISO solvers have it). The
/// coupler does not compile this set over a fluid whose pressure includes the hydrostatic head.
/// examples/duct_cavity uses it: DuctCavityForces(force::Buoyancy(p)) sets the one model with
/// parameters (its gravity), the others default.
using DuctCavityForces = ForceSet<drag::KochHillLadd, force::PressureGradient<false>, force::Buoyancy, force::Viscous,
                                  lift::LothDorganSecondOrder, force::VirtualMass>;

/// DuctCavityForces sampled per model as the study set CFDEMcoupling's switches (docs/coupling.md,
/// "Sampling per force model"): KochHillDrag with `interpolation` on, so the drag follows
/// CouplerParams::interpolation (stencil: momentum conserved to round-off; point: the fluid's value at
/// the bead, closer to CFDEMcoupling's cellPointFace); gradPForce, viscForce, MeiLift and
/// virtualMassForce with their default, off: the values of the cell holding the bead. Archimedes
/// reads no fluid field (the density is a constant).
using DuctCavityStudySampledForces =
    ForceSet<drag::KochHillLadd, Sampled<force::PressureGradient<false>, Sampling::cell>, force::Buoyancy,
             Sampled<force::Viscous, Sampling::cell>, Sampled<lift::LothDorganSecondOrder, Sampling::cell>,
             Sampled<force::VirtualMass, Sampling::cell>>;

/// A sphere settling in still fluid: drag, Archimedes buoyancy, virtual mass. No pressure-gradient
/// force, so it suits a fluid with a dynamic pressure (fluid::Piso) and one with the hydrostatic
/// head (fluid::Quiescent) alike: Buoyancy gives the hydrostatic part in both.
template <class Drag = drag::SchillerNaumann>
using SettlingForces = ForceSet<Drag, force::Buoyancy, force::VirtualMass>;

}  // namespace cfddem::coupling
