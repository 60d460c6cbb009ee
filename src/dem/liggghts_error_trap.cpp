// SPDX-License-Identifier: MIT
// Definitions of LIGGGHTS 3.8's LAMMPS_NS::Error members that throw cfddem::dem::LiggghtsError
// instead of exiting (include/cfddem/dem/liggghts/error_trap.hpp says why and how). Only the
// collective errors throw; an error raised on one rank of several aborts the communicator.
#include <cfddem/dem/liggghts/error_trap.hpp>

#include <mpi.h>

#include <liggghts/compute.h>
#include <liggghts/error.h>
#include <liggghts/fix.h>

#include <cstdio>
#include <string>

namespace {

int world_size(MPI_Comm c) {
  int n = 1;
  MPI_Comm_size(c, &n);
  return n;
}

[[noreturn]] void abort_one(MPI_Comm c, const std::string& message) {
  int me = 0;
  MPI_Comm_rank(c, &me);
  std::fprintf(stderr, "LIGGGHTS error on rank %d (aborting all ranks): %s\n", me, message.c_str());
  std::fflush(stderr);
  MPI_Abort(c, 1);
  throw cfddem::dem::LiggghtsError(message);  // not reached
}

std::string named(const char* kind, const char* style, const char* id, const char* str) {
  return std::string(kind) + " " + (style ? style : "?") + " (id " + (id ? id : "?") + "): " + (str ? str : "");
}

}  // namespace

bool cfddem::dem::detail::liggghts_error_trap_linked() noexcept { return true; }

void LAMMPS_NS::Error::all(const char*, int, const char* str) { throw cfddem::dem::LiggghtsError(str ? str : ""); }

void LAMMPS_NS::Error::universe_all(const char*, int, const char* str) {
  throw cfddem::dem::LiggghtsError(str ? str : "");
}

void LAMMPS_NS::Error::fix_error(const char*, int, Fix* fix, const char* str) {
  throw cfddem::dem::LiggghtsError(named("fix", fix ? fix->style : nullptr, fix ? fix->id : nullptr, str));
}

void LAMMPS_NS::Error::fix_error(const char*, int, Fix* fix, const char* style, const char* str) {
  throw cfddem::dem::LiggghtsError(named("fix", style, fix ? fix->id : nullptr, str));
}

void LAMMPS_NS::Error::compute_error(const char*, int, Compute* c, const char* str) {
  throw cfddem::dem::LiggghtsError(named("compute", c ? c->style : nullptr, c ? c->id : nullptr, str));
}

void LAMMPS_NS::Error::one(const char*, int, const char* str) {
  const std::string m = str ? str : "";
  if (world_size(world) > 1) abort_one(world, m);
  throw cfddem::dem::LiggghtsError(m);
}

void LAMMPS_NS::Error::universe_one(const char*, int, const char* str) {
  const std::string m = str ? str : "";
  if (world_size(MPI_COMM_WORLD) > 1) abort_one(MPI_COMM_WORLD, m);
  throw cfddem::dem::LiggghtsError(m);
}
