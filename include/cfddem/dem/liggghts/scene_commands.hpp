// SPDX-License-Identifier: MIT
/// @file scene_commands.hpp  The LIGGGHTS 3.8 input commands that set up the scene, materials and
/// contact law of dem::Liggghts (pure string building: no LIGGGHTS or MPI needed, so it is tested on
/// its own). docs/liggghts.md lists the mapping.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/dem/engine_params.hpp>
#include <cfddem/dem/material_table.hpp>
#include <cfddem/dem/rolling/cdt.hpp>
#include <cfddem/dem/rolling/epsd.hpp>
#include <cfddem/dem/rolling/none.hpp>
#include <cfddem/geometry/scene.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

namespace cfddem::dem::liggghts {

/// The `rolling_friction` keyword of pair_style gran / fix wall/gran for a cfddem rolling law.
template <class Rolling>
[[nodiscard]] std::string rolling_style() {
  if constexpr (std::is_same_v<Rolling, rolling::Cdt>) return " rolling_friction cdt";
  else if constexpr (std::is_same_v<Rolling, rolling::Epsd>) return " rolling_friction epsd";
  else return "";
}

/// A number with round-trip precision.
[[nodiscard]] inline std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

/// Distance [m] by which the LIGGGHTS box extends past the scene domain on every side: room for the
/// particles that cross an outlet face during a step(n) call (they are deleted at its end) and for
/// the solid-box meshes, which LIGGGHTS wants strictly inside its box.
[[nodiscard]] inline double box_margin(const geometry::Scene& s, const EngineParams& p) {
  return std::max(0.05 * s.domain.size().maxCoeff(), 4.0 * p.skin);
}

/// STL file of solid box @p k for a set-up tagged @p tag (the root's process id).
[[nodiscard]] inline std::filesystem::path solid_file(long long tag, std::size_t k) {
  return std::filesystem::temp_directory_path() /
         ("cfddem_liggghts_" + std::to_string(tag) + "_solid" + std::to_string(k) + ".stl");
}

/// Writes the 12 triangles of box [lo, hi] as ASCII STL with outward normals.
inline void write_box_stl(const std::filesystem::path& f, const Vec3& lo, const Vec3& hi) {
  std::ofstream o(f);
  require(static_cast<bool>(o), "Liggghts", "cannot write the solid-box mesh " + f.string());
  o << "solid cfddem_box\n";
  auto corner = [&](int i) { return Vec3(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]); };
  // each face: axis, side, and its four corners counter-clockwise seen from outside
  const std::array<std::array<int, 4>, 6> faces{{{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}}};
  for (int f = 0; f < 6; ++f) {
    Vec3 n = Vec3::Zero();
    n[f / 2] = f % 2 ? 1.0 : -1.0;
    const auto& c = faces[static_cast<std::size_t>(f)];
    for (const std::array<int, 3> t : {std::array<int, 3>{c[0], c[1], c[2]}, std::array<int, 3>{c[0], c[2], c[3]}}) {
      o << " facet normal " << num(n[0]) << ' ' << num(n[1]) << ' ' << num(n[2]) << "\n  outer loop\n";
      for (int v : t) {
        const Vec3 p = corner(v);
        o << "   vertex " << num(p[0]) << ' ' << num(p[1]) << ' ' << num(p[2]) << '\n';
      }
      o << "  endloop\n endfacet\n";
    }
  }
  o << "endsolid cfddem_box\n";
}

/// The axis (0, 1, 2) of an axis-aligned plane normal, or -1.
[[nodiscard]] inline int plane_axis(const Vec3& n) {
  for (int a = 0; a < 3; ++a)
    if (std::abs(std::abs(n[a]) - 1.0) < 1e-12 && std::abs(n[(a + 1) % 3]) < 1e-12 && std::abs(n[(a + 2) % 3]) < 1e-12)
      return a;
  return -1;
}

/// Region of the space past outlet face @p face (its particles are deleted).
[[nodiscard]] inline std::string outlet_region(int face) { return "cfddem_outlet" + std::to_string(face); }

/// The set-up commands, in order. Refuses (InvalidArgument) what LIGGGHTS' primitives cannot
/// represent. With @p write_files, writes the solid-box STL files (tagged @p tag) it refers to.
[[nodiscard]] inline std::vector<std::string> scene_commands(const geometry::Scene& s, const MaterialTable& mt,
                                                             const EngineParams& p, const std::string& rolling,
                                                             bool write_files, long long tag) {
  s.validate();
  p.validate();
  const int nt = mt.type_count();
  std::vector<std::string> c{"units si",
                             "atom_style granular",
                             "atom_modify map array",
                             "boundary f f f",
                             "newton off",
                             "communicate single vel yes",
                             // LIGGGHTS refuses Young's moduli outside [5e6, 1e9] Pa (SI) as a units sanity
                             // check; cfddem takes any positive modulus and limits dt itself (the study's
                             // parametric acrylic wall has 3.4e6 Pa)
                             "soft_particles yes",
                             "hard_particles yes"};
  const double m = box_margin(s, p);
  const Vec3 lo = s.domain.lo - Vec3::Constant(m), hi = s.domain.hi + Vec3::Constant(m);
  c.push_back("region cfddem_box block " + num(lo[0]) + " " + num(hi[0]) + " " + num(lo[1]) + " " + num(hi[1]) + " " +
              num(lo[2]) + " " + num(hi[2]) + " units box");
  c.push_back("create_box " + std::to_string(nt) + " cfddem_box");
  c.push_back("neighbor " + num(p.skin) + " bin");
  c.push_back("neigh_modify delay 0");
  c.push_back("thermo_modify lost ignore norm no");
  auto per_type = [&](const std::string& name, auto value) {
    std::string r = "fix cfddem_" + name + " all property/global " + name + " peratomtype";
    for (int a = 0; a < nt; ++a) (r += ' ') += num(value(mt.material(a)));  // (not r += " " + ...: g++ 12 -Wrestrict)
    return r;
  };
  auto per_pair = [&](const std::string& name, auto value) {
    std::string r = "fix cfddem_" + name + " all property/global " + name + " peratomtypepair " + std::to_string(nt);
    for (int a = 0; a < nt; ++a)
      for (int b = 0; b < nt; ++b) (r += ' ') += num(value(mt.interaction(a, b)));
    return r;
  };
  c.push_back(per_type("youngsModulus", [](const Material& x) { return x.youngs_modulus; }));
  c.push_back(per_type("poissonsRatio", [](const Material& x) { return x.poisson_ratio; }));
  c.push_back(per_pair("coefficientRestitution", [](const Interaction& x) { return x.restitution; }));
  c.push_back(per_pair("coefficientFriction", [](const Interaction& x) { return x.friction; }));
  if (!rolling.empty()) c.push_back(per_pair("coefficientRollingFriction", [](const Interaction& x) { return x.rolling_friction; }));
  if (rolling.find("epsd") != std::string::npos)
    c.push_back(per_pair("coefficientRollingViscousDamping", [](const Interaction& x) { return x.rolling_damping; }));
  const std::string model = "model hertz tangential history" + rolling;
  c.push_back("pair_style gran " + model);
  c.push_back("pair_coeff * *");
  c.push_back("timestep " + num(p.dt));
  const double g = p.gravity.norm();
  if (g > 0.0) {
    const Vec3 u = p.gravity / g;
    c.push_back("fix cfddem_gravity all gravity " + num(g) + " vector " + num(u[0]) + " " + num(u[1]) + " " + num(u[2]));
  }
  // cfddem's stable particle id, carried with the atom (LIGGGHTS reuses the largest tag after a deletion)
  c.push_back("fix cfddem_id all property/atom cfddemId scalar yes no no -1");
  const std::string wall = "all wall/gran " + model + " primitive type " + std::to_string(p.wall_type + 1) + " ";
  static constexpr const char* axis_plane[3] = {"xplane", "yplane", "zplane"};
  for (int f = 0; f < 6; ++f) {
    if (s.faces[static_cast<std::size_t>(f)] == geometry::FaceKind::outlet) continue;
    const int a = geometry::face_axis(f);
    c.push_back("fix cfddem_face" + std::to_string(f) + " " + wall + axis_plane[a] + " " +
                num(geometry::face_is_upper(f) ? s.domain.hi[a] : s.domain.lo[a]));
  }
  for (std::size_t k = 0; k < s.planes.size(); ++k) {
    const int a = plane_axis(s.planes[k].normal);
    if (a < 0) {
      std::string m = "Scene::planes[" + std::to_string(k) + "] has normal ";  // (appended: g++ 12 -Wrestrict)
      for (int q = 0; q < 3; ++q) (m += q ? ", " : "(") += cfddem::detail::format_value(s.planes[k].normal[q]);
      m += ')';
      m += "; LIGGGHTS primitive walls are axis-aligned planes only (use dem::Engine for oblique planes)";
      require(false, "Liggghts", m);
    }
    c.push_back("fix cfddem_plane" + std::to_string(k) + " " + wall + axis_plane[a] + " " + num(s.planes[k].point[a]));
  }
  if (!s.solids.empty()) {
    // clipped to just inside the LIGGGHTS box: a solid may extend past the domain
    const Vec3 clo = lo + Vec3::Constant(0.5 * m), chi = hi - Vec3::Constant(0.5 * m);
    std::string meshes;
    for (std::size_t k = 0; k < s.solids.size(); ++k) {
      const Vec3 blo = s.solids[k].lo.cwiseMax(clo), bhi = s.solids[k].hi.cwiseMin(chi);
      require((blo.array() < bhi.array()).all(), "Liggghts",
              "Scene::solids[" + std::to_string(k) + "] lies outside the domain");
      const auto file = solid_file(tag, k);
      if (write_files) write_box_stl(file, blo, bhi);
      c.push_back("fix cfddem_solid" + std::to_string(k) + " all mesh/surface file " + file.string() + " type " +
                  std::to_string(p.wall_type + 1));
      meshes += " cfddem_solid" + std::to_string(k);
    }
    c.push_back("fix cfddem_solids all wall/gran " + model + " mesh n_meshes " + std::to_string(s.solids.size()) +
                " meshes" + meshes);
  }
  c.push_back("fix cfddem_integrate all nve/sphere");
  // CFDEMcoupling's coupling fixes: per-atom Ksl, uf and dragforce, F += Ksl (uf - v) + dragforce
  // every step (couple_every 0: the data arrive through the library interface, not on a schedule)
  c.push_back("fix cfddem_cfd all couple/cfd couple_every 0 mpi");
  c.push_back("fix cfddem_cfd_force all couple/cfd/force/implicit");
  for (int f = 0; f < 6; ++f) {
    if (s.faces[static_cast<std::size_t>(f)] != geometry::FaceKind::outlet) continue;
    const int a = geometry::face_axis(f);
    Vec3 rlo = lo - Vec3::Constant(m), rhi = hi + Vec3::Constant(m);  // past the LIGGGHTS box
    if (geometry::face_is_upper(f)) rlo[a] = s.domain.hi[a];
    else rhi[a] = s.domain.lo[a];
    c.push_back("region " + outlet_region(f) + " block " + num(rlo[0]) + " " + num(rhi[0]) + " " + num(rlo[1]) + " " +
                num(rhi[1]) + " " + num(rlo[2]) + " " + num(rhi[2]) + " units box");
  }
  return c;
}

/// Removes the STL files scene_commands wrote (LIGGGHTS has read them by then).
inline void remove_scene_files(const geometry::Scene& s, long long tag) {
  std::error_code ec;
  for (std::size_t k = 0; k < s.solids.size(); ++k) std::filesystem::remove(solid_file(tag, k), ec);
}

/// `create_atoms` for one sphere of cfddem material @p type at @p x.
[[nodiscard]] inline std::string create_atom_command(int type, const Vec3& x) {
  return "create_atoms " + std::to_string(type + 1) + " single " + num(x[0]) + " " + num(x[1]) + " " + num(x[2]) +
         " units box";
}

}  // namespace cfddem::dem::liggghts
