// SPDX-License-Identifier: MIT
// Output a user can analyse: the per-particle force breakdown of a coupled run (drag, each model,
// lift, total) against its definitions and the coupler's sums; the same frame written as VTK in
// the three encodings (ASCII, base64, appended raw) and as CSV, with the coupling arrays. The
// frames are kept in coupled_frames/ for the decoding check (check_vtk_files.py, python3's own XML,
// base64 and struct modules) and the ParaView load test (check_paraview.py under pvpython).
#include <cfddem/coupling.hpp>
#include <cfddem/coupling/force_breakdown.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/dem/insert/feeder.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/io/coupling_output.hpp>
#include <cfddem/io/grid_csv.hpp>
#include <cfddem/io/grid_vtk.hpp>
#include <cfddem/io/particles_csv.hpp>
#include <cfddem/io/particles_vtk.hpp>
#include <cfddem/models.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace cfddem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

using Forces = coupling::DuctCavityForces;
using Sim = coupling::Coupler<fluid::Piso, dem::Engine<>, Forces>;

geometry::Scene box() {
  geometry::Scene s;
  s.domain = geometry::Box{Vec3::Zero(), Vec3(8e-3, 12e-3, 8e-3)};
  s.faces[3] = geometry::FaceKind::outlet;
  return s;
}

dem::Engine<> engine() {
  dem::EngineParams ep;
  ep.dt = 1e-5;
  ep.skin = 0.35e-3;
  // a soft glass: no dt limit trouble at this step
  return dem::Engine<>(box(), dem::MaterialTable({Material{2500.0, 5e6, 0.3}}, dem::Interaction{}), ep);
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("per-particle force breakdown and the coupled frame in every format", "[io][output][coupling]") {
  fluid::Piso::Params pp;
  pp.cell_size = 2e-3;
  fluid::Piso fl(box(), fluid::Inlet{}, pp);
  fl.set_velocity([](const Vec3& x) { return Vec3(0.02 * x[1] / 12e-3, -0.01 * x[0] / 8e-3, 0.005); });
  dem::Engine<> eng = engine();
  const double r = 0.6e-3;
  eng.add_particle(0, r, Vec3(2.05e-3, 3.9e-3, 4.0e-3), Vec3(0.01, -0.05, 0.0));
  eng.add_particle(0, r, Vec3(5.5e-3, 6.0e-3, 2.2e-3), Vec3(-0.02, 0.01, 0.03));
  eng.add_particle(0, r, Vec3(4.0e-3, 8.1e-3, 5.9e-3), Vec3(0.0, 0.0, -0.04));
  coupling::CouplerParams cp;
  cp.dt_fluid = 1e-4;
  cp.override_advice = true;
  cp.print_advice = false;
  Sim sim(fl, eng, cp);
  sim.initialize();
  sim.step();
  sim.step();

  const coupling::ForceBreakdown b = coupling::force_breakdown(sim);
  const std::vector<std::string> expect = {"drag",    "pressure_gradient", "buoyancy", "viscous", "mei_loth_dorgan",
                                           "virtual_mass", "lift", "total"};
  REQUIRE(b.names == expect);
  const Index n = eng.particle_count();
  for (Index p = 0; p < n; ++p) {
    INFO("particle " << p);
    REQUIRE(sim.coupled(p));
    // drag: beta (u_f - v) with the coupler's beta and u_f
    const Vec3 drag = sim.beta()[p] * (sim.fluid_velocity().col(p) - eng.velocities().col(p));
    CHECK((b.find("drag")->col(p) - drag).norm() <= 1e-15 * drag.norm());
    CHECK(drag.norm() > 1e-9);  // a real exchange
    // buoyancy: Archimedes, -rho_f V g = rho_f (4/3) pi r^3 g upward (8.875e-6 N)
    const Vec3 fb = b.find("buoyancy")->col(p);
    CHECK_THAT(fb.y(), WithinRel(1000.0 * 4.0 / 3.0 * pi * r * r * r * standard_gravity, 1e-12));
    CHECK(std::abs(fb.x()) + std::abs(fb.z()) == 0.0);
    // the explicit models add up to the force the DEM holds (refresh_dem_data on: same input)
    Vec3 sum = Vec3::Zero();
    for (const char* m : {"pressure_gradient", "buoyancy", "viscous", "mei_loth_dorgan", "virtual_mass"})
      sum += b.find(m)->col(p);
    CHECK((sum - sim.explicit_force().col(p)).norm() <= 1e-13 * sim.explicit_force().col(p).norm());
    CHECK(b.find("lift")->col(p) == b.find("mei_loth_dorgan")->col(p));
    CHECK((b.find("total")->col(p) - (drag + sim.explicit_force().col(p))).norm() <= 1e-15 * drag.norm());
  }

  // the frame: particles and fluid, three VTK encodings and CSV, into coupled_frames/
  const std::string dir = "coupled_frames";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const io::ParticleTable t = io::dem_table(eng);
  const std::vector<io::NamedArray> pa = io::coupled_particle_arrays(sim), ca = io::coupled_cell_arrays(sim);
  CHECK(pa.size() == expect.size() + 3);  // forces, u_f, eps_f, beta
  for (const char* enc : {"ascii", "base64", "appended"}) {
    io::PvdSeries beads(dir + "/beads_" + std::string(enc) + ".pvd"), fluid(dir + "/fluid_" + std::string(enc) + ".pvd");
    for (int k = 0; k < 2; ++k) {
      const std::string stem = std::string(enc) + "_" + std::to_string(k);
      io::write_particles_vtp(dir + "/beads_" + stem + ".vtp", t, pa, io::vtk_encoding(enc));
      io::write_grid_vtr(dir + "/fluid_" + stem + ".vtr", fl, io::vtk_encoding(enc), ca);
      beads.add(sim.time() + k * 1e-4, "beads_" + stem + ".vtp");
      fluid.add(sim.time() + k * 1e-4, "fluid_" + stem + ".vtr");
    }
  }
  io::write_particles_csv(dir + "/beads.csv", t, pa);
  io::write_grid_csv(dir + "/fluid.csv", fl, ca);
  // binary files are smaller than ASCII (each double 8 bytes against 23 characters)
  const auto size = [&](const std::string& f) { return std::filesystem::file_size(dir + "/" + f); };
  CHECK(size("fluid_appended_0.vtr") < size("fluid_ascii_0.vtr") / 2);
  CHECK(size("fluid_base64_0.vtr") < size("fluid_ascii_0.vtr") * 2 / 3);
  CHECK(size("fluid_appended_0.vtr") < size("fluid_base64_0.vtr"));
  // the CSV holds the documented columns and still loads as a bed
  const std::string head = slurp(dir + "/beads.csv").substr(0, slurp(dir + "/beads.csv").find('\n'));
  CHECK(head.rfind("id,x,y,z,radius,vx,vy,vz,omegax,omegay,omegaz,type,force_drag_x,force_drag_y,force_drag_z,", 0) == 0);
  CHECK(head.find(",force_total_x,force_total_y,force_total_z,u_f_x,u_f_y,u_f_z,eps_f,beta") != std::string::npos);
  const io::ParticleTable back = io::read_particles_csv(dir + "/beads.csv");
  CHECK(back.id == t.id);
  CHECK(back.x == t.x);
  const std::string fhead = slurp(dir + "/fluid.csv").substr(0, slurp(dir + "/fluid.csv").find('\n'));
  CHECK(fhead == "cell,i,j,k,x,y,z,solid,p,eps_f,Ksl,U_x,U_y,U_z,U_s_x,U_s_y,U_s_z,f_particles_x,f_particles_y,f_particles_z");
  // 4 x 6 x 4 cells: a header and 96 rows
  std::istringstream rows(slurp(dir + "/fluid.csv"));
  std::string line;
  long count = -1;
  while (std::getline(rows, line)) ++count;
  CHECK(count == 96);
  // wrong lengths are refused
  std::vector<io::NamedArray> bad = pa;
  bad[0].values.pop_back();
  REQUIRE_THROWS_WITH(io::write_particles_vtp(dir + "/bad.vtp", t, bad), Contains("array 'force_drag' has 2 tuples for 3"));
  REQUIRE_THROWS_WITH(io::write_particles_csv(dir + "/bad.csv", t, bad), Contains("array 'force_drag' has 2 tuples"));
  REQUIRE_THROWS_WITH(io::write_grid_vtr(dir + "/bad.vtr", fl, io::VtkEncoding::ascii, bad),
                      Contains("tuples for 96 cells"));
  REQUIRE_THROWS_WITH(io::vtk_encoding("zip"), Contains("not one of: ascii, base64, appended"));
  std::filesystem::remove(dir + "/bad.vtp");
  std::filesystem::remove(dir + "/bad.csv");
  std::filesystem::remove(dir + "/bad.vtr");

  // feeding during the coupled run: 20000 beads/s over 2 coupling steps of 1e-4 s = 4 new beads,
  // zeros in the output until the coupler has coupled them, real forces after its next step
  dem::FeedParams fp;
  fp.region = geometry::Box{Vec3(1e-3, 9e-3, 1e-3), Vec3(7e-3, 11.5e-3, 7e-3)};
  fp.rate = 20000.0;
  fp.diameters = dem::UniformSize{0.8e-3, 1.0e-3};
  fp.start = eng.time();
  dem::Feeder feeder(box(), fp);
  sim.step();
  sim.step();
  REQUIRE(feeder.feed(eng) == 4);
  REQUIRE(eng.particle_count() == 7);
  const std::vector<io::NamedArray> before = io::coupled_particle_arrays(sim);
  CHECK(before[0].tuples() == 7);
  CHECK(before[0].values[3 * 6 + 1] == 0.0);  // the newest bead: not coupled yet
  sim.step();
  const coupling::ForceBreakdown after = coupling::force_breakdown(sim);
  for (Index p = 3; p < 7; ++p) {
    INFO("fed bead " << p);
    CHECK(sim.coupled(p));
    CHECK(after.find("drag")->col(p).norm() > 0.0);
    CHECK(after.find("buoyancy")->col(p).y() > 0.0);
  }
}
