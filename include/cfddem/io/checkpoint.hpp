// SPDX-License-Identifier: MIT
/// @file checkpoint.hpp  One call to write the complete state of a simulation part (a coupler, an
/// engine, a fluid solver) to a checkpoint file, one call to read it back (docs/checkpoint.md).
///
///     io::write_checkpoint("run.ckpt", coupler);  // fluid, DEM, correction and coupler state
///     ...                                          // a new process builds the same composition
///     io::read_checkpoint("run.ckpt", coupler);   // throws InvalidArgument on any mismatch
///
/// The guarantee: a run of N steps, and a run of N/2 steps, checkpoint, a new process, read, N/2
/// steps end in bitwise the same state on the same thread count (tests/io/checkpoint_restart.cpp).
#pragma once

#include <cfddem/core/checkpoint_archive.hpp>

#include <filesystem>

namespace cfddem::io {

/// Writes @p part's state to @p path (via "<path>.tmp" and a rename: the previous file stays intact
/// until the new one is complete). Throws InvalidArgument when the file cannot be written.
template <checkpoint::Checkpointable T>
void write_checkpoint(const std::filesystem::path& path, const T& part) {
  checkpoint::Writer w;
  part.save_state(w);
  w.write_file(path);
}

/// Reads @p path into @p part, built with the same configuration as the part that wrote it. The file
/// is checked whole (length, version, checksums) before anything is read; then every section, policy
/// name, configuration hash and record is checked, and every section of the file must be read.
/// Throws InvalidArgument naming the file and what does not match.
template <checkpoint::Checkpointable T>
void read_checkpoint(const std::filesystem::path& path, T& part) {
  checkpoint::Reader r(path);
  part.load_state(r);
  r.finish();
}

}  // namespace cfddem::io
