// SPDX-License-Identifier: MIT
// docs/ARCHITECTURE.md's code and error messages, compiled and run: the lines between the two
// "architecture snippet" markers must appear in the page (architecture_snippet_check.cmake), and the
// page (argv[1]) must quote the two messages this program gets from the library, verbatim.
#include <cfddem/coupling.hpp>
#include <cfddem/dem/engine.hpp>
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/models.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  std::ifstream file(argv[1]);
  std::stringstream doc;
  doc << file.rdbuf();
  int quoted = 0;
  auto check = [&](const char* message) {
    const bool found = doc.str().find(message) != std::string::npos;
    std::printf("%s: %s\n", found ? "quoted" : "NOT QUOTED", message);
    quoted += found ? 1 : 0;
  };
  using namespace cfddem;
  geometry::Scene box;
  box.domain = geometry::Box{Vec3::Zero(), Vec3::Constant(0.01)};
  fluid::Piso::Params fp;
  fp.cell_size = 2.5e-3;
  fluid::Piso fluid(box, fluid::Inlet{}, fp);
  dem::EngineParams ep;
  ep.dt = 1e-6;
  ep.skin = 5e-4;
  dem::Engine<dem::contact::HertzMindlin, dem::rolling::Cdt> engine(box, dem::MaterialTable({Material{}}), ep);
  coupling::CouplerParams coupler_params;
  coupler_params.dt_fluid = 1e-4;
  coupler_params.print_advice = false;
  // architecture snippet
  using Forces = coupling::ForceSet<drag::KochHillLadd, lift::LothDorgan, force::PressureGradient<false>,
                                    force::Buoyancy>;
  using Sim = coupling::Coupler<fluid::Piso, dem::Engine<dem::contact::HertzMindlin, dem::rolling::Cdt>, Forces,
                                void_fraction::Divided, smoothing::ConstantDiffusion>;
  Sim sim(fluid, engine, coupler_params);
  // architecture snippet
  int thrown = 0;
  try {
    dem::MaterialTable bad({Material{}}, dem::Interaction{.restitution = 1.2});
  } catch (const InvalidArgument& e) {
    check(e.what());
    ++thrown;
  }
  // the first-program mistake: Archimedes along -z, the DEM's gravity along -y
  Sim wrong(fluid, engine, coupler_params, Forces(force::Buoyancy(force::Buoyancy::Params{Vec3(0.0, 0.0, -9.81)})));
  try {
    wrong.initialize();
  } catch (const InvalidArgument& e) {
    check(e.what());
    ++thrown;
  }
  return thrown == 2 && quoted == 2 && sim.dt() == 1e-4 ? 0 : 1;
}
