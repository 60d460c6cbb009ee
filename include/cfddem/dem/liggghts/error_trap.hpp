// SPDX-License-Identifier: MIT
/// @file error_trap.hpp  How a LIGGGHTS error reaches dem::Liggghts as an exception instead of a
/// process exit.
///
/// LIGGGHTS 3.8 (Debian's libliggghts3) has no exception mode: its LAMMPS_NS::Error::all (and
/// fix_error, compute_error, one, universe_all, universe_one) print the message, call MPI_Finalize
/// and exit(1), and library.h has no lammps_has_error / lammps_get_last_error_message. The shared
/// library calls these members through its procedure linkage table, so a definition in the program
/// takes precedence (ELF symbol interposition). The target cfddem::liggghts links such definitions
/// (src/dem/liggghts_error_trap.cpp): they throw LiggghtsError with LIGGGHTS' message, which
/// unwinds through the LIGGGHTS call back to dem::Liggghts. An error raised on one rank only
/// (Error::one, universe_one) can be thrown only in a one-rank run; with more ranks it prints the
/// message and calls MPI_Abort, as LIGGGHTS does, since the other ranks would otherwise wait forever.
#pragma once

#include <stdexcept>
#include <string>

namespace cfddem::dem {

/// An error LIGGGHTS raised (its message, without the source location). dem::Liggghts turns it into
/// cfddem::InvalidArgument (a command it built from the user's input was refused) or
/// cfddem::NumericalError (a run failed), naming the command.
class LiggghtsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
/// Defined next to the interposed LAMMPS_NS::Error members; returns true. Calling it makes the
/// linker keep that object file, so a program that uses dem::Liggghts always has the trap.
bool liggghts_error_trap_linked() noexcept;
}  // namespace detail

}  // namespace cfddem::dem
