// SPDX-License-Identifier: MIT
// The outputs that follow particles use the DEM's stable ids: CsvTimeSeries keys its rows by id and
// keeps following each particle across the engine's cell-order re-sort, and VtkSeries writes the
// DEM id (not the array index) as "id". Four spheres settle side by side, inserted in an order that
// is not the cell order, so the engine's re-sort (reorder_every) permutes them mid-run.
#include "coupler_settling.hpp"

#include <cfddem/coupling/observer.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace cfddem;

namespace {
/// The integers of the DataArray named "id" in a .vtp file written by io::write_particles_vtp.
std::vector<std::int64_t> vtp_ids(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::vector<std::int64_t> ids;
  bool in = false;
  for (std::string l; std::getline(f, l);) {
    if (l.find("Name=\"id\"") != std::string::npos) {
      in = true;
      continue;
    }
    if (in && l.find("</DataArray>") != std::string::npos) break;
    if (in) ids.push_back(std::stoll(l));
  }
  return ids;
}
}  // namespace

TEST_CASE("CsvTimeSeries and VtkSeries follow the DEM's ids across a re-sort", "[coupling][observer][remap]") {
  const auto dir = std::filesystem::temp_directory_path() / "cfddem_observer_ids_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const double h = 1.5e-3;
  const geometry::Scene s = settling::column(h, 8, 0.02);
  fluid::Piso fl(s, fluid::Inlet{}, settling::water(h, 1e-9, 1e-7));
  dem::EngineParams ep;
  ep.dt = 1e-5;
  ep.gravity = settling::gravity;
  ep.skin = 0.35e-3;
  ep.reorder_every = 2000;  // the first re-sort after 20 of the 40 coupling steps
  dem::Engine<> eng(s, dem::MaterialTable({Material{settling::rho_p, 5e6, 0.25}}), ep);
  const double w = 8 * h;
  std::array<Vec3, 4> release;
  for (int k = 0; k < 4; ++k) {  // cell order (z, then y, then x) is ids 1, 0, 3, 2
    release[static_cast<std::size_t>(k)] =
        Vec3((k % 2 ? 0.3 : 0.7) * w, s.domain.hi[1] - 0.004 - 0.0025 * k, (k < 2 ? 0.3 : 0.7) * w);
    eng.add_particle(0, 0.5e-3, release[static_cast<std::size_t>(k)]);
  }
  using FS = coupling::ForceSet<drag::SchillerNaumann, force::Buoyancy>;
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-3;
  cp.print_advice = false;
  coupling::Coupler<fluid::Piso, dem::Engine<>, FS> c(fl, eng, cp, FS(drag::SchillerNaumann{}, force::Buoyancy{}));
  {
    coupling::Observers obs(coupling::CsvTimeSeries((dir / "series.csv").string(), {0, 1, 2, 3}),
                            coupling::VtkSeries(dir.string(), "t", 1));
    coupling::run(c, 0.04, obs);
  }
  // the engine did re-sort: index 0 no longer holds id 0, so an index-keyed series would jump
  const std::vector<std::int64_t> final_ids(eng.ids().begin(), eng.ids().end());
  REQUIRE(final_ids != std::vector<std::int64_t>({0, 1, 2, 3}));

  // CSV: every row of id k stays on its sphere's vertical line (the spheres fall straight down,
  // 3.6 mm apart sideways) and falls monotonically; the last row is where the DEM has that id now
  std::ifstream csv(dir / "series.csv");
  std::string line;
  std::getline(csv, line);
  REQUIRE(line.rfind("time_s,id,x_m,y_m,z_m", 0) == 0);
  std::map<std::int64_t, std::vector<Vec3>> rows;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    rows[static_cast<std::int64_t>(v[1])].push_back(Vec3(v[2], v[3], v[4]));
  }
  REQUIRE(rows.size() == 4);
  for (std::int64_t id = 0; id < 4; ++id) {
    INFO("id " << id);
    const auto& r = rows[id];
    REQUIRE(r.size() == 41);  // initialisation + 40 steps
    const Vec3 x0 = release[static_cast<std::size_t>(id)];
    for (std::size_t k = 0; k < r.size(); ++k) {
      CHECK(std::abs(r[k][0] - x0[0]) < 1e-4);
      CHECK(std::abs(r[k][2] - x0[2]) < 1e-4);
      if (k > 0) CHECK(r[k][1] <= r[k - 1][1]);
    }
    CHECK((r.back() - Vec3(eng.positions().col(eng.particles().index_of(id)))).norm() < 1e-9);
  }

  // VTK: the first file lists the insertion order, the last one the DEM's ids in array order
  CHECK(vtp_ids(dir / "t_particles_0.vtp") == std::vector<std::int64_t>({0, 1, 2, 3}));
  CHECK(vtp_ids(dir / "t_particles_40.vtp") == final_ids);
  std::filesystem::remove_all(dir);
}
