// SPDX-License-Identifier: MIT
/// @file io.hpp  Umbrella of the io layer: particle CSV and VTK (.vtp/.pvd), grid VTK, slice CSV,
/// progress, the programs' OpenMP wait policy.
#pragma once

#include <cfddem/io/coupling_output.hpp>
#include <cfddem/io/grid_csv.hpp>
#include <cfddem/io/checkpoint.hpp>
#include <cfddem/io/grid_vtk.hpp>
#include <cfddem/io/load_bed.hpp>
#include <cfddem/io/named_array.hpp>
#include <cfddem/io/omp_wait.hpp>
#include <cfddem/io/particles_csv.hpp>
#include <cfddem/io/particles_vtk.hpp>
#include <cfddem/io/progress.hpp>
#include <cfddem/io/slice_csv.hpp>
#include <cfddem/io/vtk_xml.hpp>
