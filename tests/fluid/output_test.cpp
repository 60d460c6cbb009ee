// SPDX-License-Identifier: MIT
// VTK rectilinear-grid and centre-plane CSV output: structure and values read back.
#include <cfddem/fluid/cartesian/piso.hpp>
#include <cfddem/geometry/duct_cavity.hpp>
#include <cfddem/io/grid_vtk.hpp>
#include <cfddem/io/slice_csv.hpp>

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

using namespace cfddem;

TEST_CASE("VTK grid and centre-plane CSV", "[fluid][io]") {
  fluid::Piso::Params p;
  p.cell_size = 0.02 / 4;
  fluid::Inlet in;
  in.u_mean = 0.01;
  in.shape = fluid::InletShape::uniform;
  fluid::Piso s(geometry::duct_cavity(), in, p);
  s.set_velocity([](const Vec3&) { return Vec3(0.0, 0.0, 0.01); });
  s.set_pressure([](const Vec3& x) { return -x.z(); });
  const std::string vtk = "fluid_output_test.vtk", csv = "fluid_output_test.csv";
  io::write_grid_vtk(vtk, s);
  std::ifstream f(vtk);
  std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  CHECK(all.find("DATASET RECTILINEAR_GRID") != std::string::npos);
  CHECK(all.find("DIMENSIONS 5 7 35") != std::string::npos);  // 4 x 6 x 34 cells
  CHECK(all.find("CELL_DATA 816") != std::string::npos);
  for (const char* name : {"SCALARS solid int 1", "SCALARS p double 1", "SCALARS eps_f double 1",
                           "SCALARS Ksl double 1", "VECTORS U double"})
    CHECK(all.find(name) != std::string::npos);
  io::write_centre_plane_csv(csv, s, 0, 0.0, 0.01);
  std::ifstream g(csv);
  std::string line;
  std::getline(g, line);
  CHECK(line == "y,z,Ux,Uy,Uz,magU_over_uref,p");
  long rows = 0;
  while (std::getline(g, line)) ++rows;
  // the x = 0 plane lies on a cell face: one row per fluid cell of the layer x in [0, h). Hand count
  // at 4 cells per Dh: channel 4 (y) x 34 (z) minus the block 4 x 4, plus the cavity 2 x 16
  CHECK(rows == 4 * 34 - 4 * 4 + 2 * 16);
  CHECK_THROWS_AS(io::write_grid_vtk("/nonexistent-dir/x.vtk", s), InvalidArgument);
  std::remove(vtk.c_str());
  std::remove(csv.c_str());
}
