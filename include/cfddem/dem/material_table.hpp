// SPDX-License-Identifier: MIT
/// @file material_table.hpp  Per-type materials and per-type-pair interaction coefficients
/// (restitution, sliding friction, rolling friction, rolling damping). Wall materials are ordinary
/// types; the engine's EngineParams::wall_type picks the one its scene walls use.
#pragma once

#include <cfddem/core/material.hpp>
#include <cfddem/core/validate.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace cfddem::dem {

/// Interaction coefficients of one type pair (symmetric).
struct Interaction {
  double restitution = 0.69;      ///< e [-], in (0, 1]; e = 1 switches the normal and tangential dashpots off
  double friction = 0.4;          ///< sliding (Coulomb) friction mu [-], >= 0
  double rolling_friction = 0.0;  ///< mu_r [-], >= 0 (read by rolling::Cdt and rolling::Epsd)
  double rolling_damping = 0.0;   ///< eta_r [-], >= 0 (rolling::Epsd viscous damping factor)

  /// Throws InvalidArgument naming the field; @p owner prefixes the message.
  void validate(std::string_view owner = "Interaction") const {
    require_in_range(owner, "restitution", restitution, "", 0.0, Bound::open, 1.0, Bound::closed,
                     "e = 0 is not representable by the viscoelastic law; use a small positive value");
    require_non_negative(owner, "friction", friction, "");
    require_non_negative(owner, "rolling_friction", rolling_friction, "");
    require_non_negative(owner, "rolling_damping", rolling_damping, "");
  }
};

/// Materials by type index and a symmetric table of pair interactions.
class MaterialTable {
 public:
  MaterialTable() = default;
  /// All pairs get @p all_pairs; set individual pairs with set_interaction(). Validates everything.
  explicit MaterialTable(std::vector<Material> materials, const Interaction& all_pairs = {})
      : materials_(std::move(materials)) {
    require(!materials_.empty(), "MaterialTable", "needs at least one material");
    for (std::size_t i = 0; i < materials_.size(); ++i)
      materials_[i].validate("MaterialTable: material[" + std::to_string(i) + "]");
    all_pairs.validate("MaterialTable: interaction");
    pairs_.assign(materials_.size() * materials_.size(), all_pairs);
  }

  /// Sets the interaction of types @p i and @p j (both orders). Throws InvalidArgument on a bad
  /// index or bad coefficients.
  void set_interaction(int i, int j, const Interaction& in) {
    check_type_(i);
    check_type_(j);
    in.validate("MaterialTable: interaction(" + std::to_string(i) + ", " + std::to_string(j) + ")");
    pairs_[idx_(i, j)] = in;
    pairs_[idx_(j, i)] = in;
  }

  [[nodiscard]] int type_count() const noexcept { return static_cast<int>(materials_.size()); }
  [[nodiscard]] const Material& material(int i) const { return materials_.at(static_cast<std::size_t>(i)); }
  [[nodiscard]] const Interaction& interaction(int i, int j) const { return pairs_.at(idx_(i, j)); }
  /// Throws InvalidArgument unless 0 <= i < type_count().
  void check_type(int i, std::string_view owner = "MaterialTable") const {
    require(i >= 0 && i < type_count(), owner,
            "type = " + std::to_string(i) + " out of range [0, " + std::to_string(type_count()) + ")");
  }

 private:
  std::vector<Material> materials_;
  std::vector<Interaction> pairs_;  // row-major type_count x type_count

  [[nodiscard]] std::size_t idx_(int i, int j) const noexcept {
    return static_cast<std::size_t>(i) * materials_.size() + static_cast<std::size_t>(j);
  }
  void check_type_(int i) const { check_type(i); }
};

}  // namespace cfddem::dem
