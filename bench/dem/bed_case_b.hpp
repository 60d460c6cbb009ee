// SPDX-License-Identifier: MIT
/// @file bed_case_b.hpp  Shared set-up of the DEM throughput programs: the LIGGGHTS anchor's case B
/// (the LIGGGHTS anchor's case B, docs/dem_performance.md) on the settled 7,000-sphere bed.
#pragma once

#include <cfddem/dem/engine.hpp>
#include <cfddem/io/particles_csv.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace cfddem::bench {

/// The six planes x = 0, 0.02; y = -0.01, 0.02; z = 0.03, 0.11 as the faces of the domain box.
inline geometry::Scene case_b_scene() {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3(0.0, -0.01, 0.03), Vec3(0.02, 0.02, 0.11)};
  return s;  // all six faces are walls
}

/// Type 0 = glass particles, type 1 = walls. Y = 6.25086e8 Pa for both (Y*pp = 3.3e8 Pa), nu 0.23 /
/// 0.37, density 2500; e 0.69, mu 0.4 everywhere, mu_r 1.0 pp and 0.7 pw.
inline dem::MaterialTable case_b_materials() {
  const double y = 2.0 * (1.0 - 0.23 * 0.23) * 3.3e8;
  dem::MaterialTable m({Material{2500.0, y, 0.23}, Material{2500.0, y, 0.37}},
                       dem::Interaction{0.69, 0.4, 1.0, 0.0});
  m.set_interaction(0, 1, dem::Interaction{0.69, 0.4, 0.7, 0.0});
  m.set_interaction(1, 1, dem::Interaction{0.69, 0.4, 0.7, 0.0});
  return m;
}

/// dt 4.3e-6 s, skin 7e-4 m, gravity 9.81 m/s^2 in -y, wall type 1.
inline dem::EngineParams case_b_params() {
  dem::EngineParams p;
  p.dt = 4.3e-6;
  p.skin = 7e-4;
  p.gravity = cfddem::default_gravity();  // (0, -9.81, 0) m/s^2
  p.expected_impact_speed = 1.0;
  p.max_dt_fraction = 0.6;  // case B runs at 0.57 of the Rayleigh time
  p.wall_type = 1;
  return p;
}

/// Finds the shared bed: $CFDDEM_SHARED/data/<name>, <source>/../shared/data/<name>, then
/// ../shared/data and shared/data relative to the working directory and its parents. Empty if none.
inline std::string find_shared_file(const std::string& name) {
  std::vector<std::filesystem::path> c;
  if (const char* e = std::getenv("CFDDEM_SHARED")) c.emplace_back(std::filesystem::path(e) / "data" / name);
#ifdef CFDDEM_SOURCE_DIR
  c.emplace_back(std::filesystem::path(CFDDEM_SOURCE_DIR) / ".." / "shared" / "data" / name);
#endif
  std::filesystem::path d = std::filesystem::current_path();
  for (int up = 0; up < 5; ++up) {
    c.emplace_back(d / "shared" / "data" / name);
    c.emplace_back(d / ".." / "shared" / "data" / name);
    if (!d.has_parent_path() || d.parent_path() == d) break;
    d = d.parent_path();
  }
  for (const auto& p : c)
    if (std::filesystem::exists(p)) return std::filesystem::weakly_canonical(p).string();
  return {};
}

/// Geometric contact counts of a table against the six case-B planes (centre distance < r_i + r_j;
/// plane distance < r), computed by brute force over cells, independent of the engine.
struct GeometricContacts {
  Index pairs = 0;
  Index walls = 0;
};
inline GeometricContacts count_contacts(const Vec3Field& x, const ScalarField& r, const geometry::Scene& s) {
  GeometricContacts g;
  dem::VerletList l(dem::VerletList::Params{0.0});
  std::vector<std::int64_t> ids(static_cast<std::size_t>(x.cols()));
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<std::int64_t>(i);
  l.build(x, r, ids);
  g.pairs = l.num_pairs();
  for (Index i = 0; i < x.cols(); ++i)
    for (int f = 0; f < 6; ++f)
      if (s.face_plane(f).signed_distance(x.col(i)) < r[i]) ++g.walls;
  return g;
}

}  // namespace cfddem::bench
