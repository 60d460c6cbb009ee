// SPDX-License-Identifier: MIT
/// @file force_breakdown.hpp  The fluid force on every particle split by model, for output and
/// analysis (docs/output.md): drag, each explicit model of the force set, the lift laws' sum, the
/// Basset history (when on) and the total, as the DEM holds them after a coupling step.
///
/// The coupler keeps only the sums (beta and the explicit force); the breakdown evaluates each
/// model again with Coupler::particle_input(p) (Coupler::model_input<M>(p) for a model with its own
/// sampling, fluid_sampling.hpp), once per output frame (the models are pure
/// functions). With refresh_dem_data on (the default) that input is the one the DEM's forces came
/// from, so the explicit models add up to Coupler::explicit_force() (less the Basset part) to
/// round-off; with it off, the fluid has stepped since the forces were computed and the breakdown
/// is of the current fluid state. Drag is beta (u_f - v) at the coupling instant with the coupler's
/// beta() (the DEM applies it with the current velocity through the interval; with
/// DragUpdate::crank_nicolson it uses beta / (1 + alpha k)).
#pragma once

#include <cfddem/core/types.hpp>
#include <cfddem/coupling/fluid_sampling.hpp>
#include <cfddem/models/drag/concepts.hpp>
#include <cfddem/models/force/concepts.hpp>
#include <cfddem/models/lift/concepts.hpp>

#include <string>
#include <type_traits>
#include <vector>

namespace cfddem::coupling {

/// Per-particle forces [N], one column per particle in the DEM's index order at the call.
struct ForceBreakdown {
  std::vector<std::string> names;  ///< "drag", one per explicit model (its name), "lift" (sum of the lift laws, when any), "basset_history" (when on), "total"
  std::vector<Vec3Field> forces;   ///< in the order of names
  /// The force named @p name, or nullptr.
  [[nodiscard]] const Vec3Field* find(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return &forces[k];
    return nullptr;
  }
};

/// The breakdown of the file comment for coupler @p c (a coupling::Coupler after initialize() or a
/// step, before the DEM moves again). Uncoupled particles get zeros.
template <class C>
[[nodiscard]] ForceBreakdown force_breakdown(const C& c) {
  const auto& dem = c.dem();
  const Index n = static_cast<Index>(dem.particle_count());
  ForceBreakdown b;
  auto add = [&](std::string name) {
    b.names.push_back(std::move(name));
    b.forces.emplace_back(Vec3Field::Zero(3, n));
    return b.forces.size() - 1;
  };
  const std::size_t drag = add("drag");
  std::vector<std::size_t> model_slot;
  bool any_lift = false;
  c.forces().for_each([&](const auto& m) {
    using M = std::remove_cvref_t<decltype(m)>;
    if constexpr (!drag::DragLaw<M> && !force::is_noop_v<M>) model_slot.push_back(add(std::string(M::name)));
    if constexpr (lift::LiftLaw<M>) any_lift = true;
  });
  const std::size_t lift_slot = any_lift ? add("lift") : 0;
  const bool history = c.params().history;
  const std::size_t basset = history ? add("basset_history") : 0;
  const std::size_t total = add("total");
  if (c.beta().size() != n) return b;  // the coupler has not seen this particle set yet: zeros
  const Vec3Field& v = dem.velocities();
  for (Index p = 0; p < n; ++p) {
    if (!c.coupled(p)) continue;
    b.forces[drag].col(p) = c.beta()[p] * (c.fluid_velocity().col(p) - v.col(p));
    const force::ForceInput in = c.particle_input(p);
    std::size_t k = 0;
    Vec3 sum = Vec3::Zero();
    c.forces().for_each([&](const auto& m) {
      using M = std::remove_cvref_t<decltype(m)>;
      if constexpr (!drag::DragLaw<M> && !force::is_noop_v<M>) {
        const Vec3 f = [&]() -> Vec3 {
          if constexpr (is_sampled_v<M>) return m.force(c.template model_input<M>(p));
          else return m.force(in);
        }();
        b.forces[model_slot[k++]].col(p) = f;
        sum += f;
        if constexpr (lift::LiftLaw<M>) b.forces[lift_slot].col(p) += f;
      }
    });
    if (history) b.forces[basset].col(p) = c.explicit_force().col(p) - sum;
    b.forces[total].col(p) = b.forces[drag].col(p) + c.explicit_force().col(p);
  }
  return b;
}

}  // namespace cfddem::coupling
