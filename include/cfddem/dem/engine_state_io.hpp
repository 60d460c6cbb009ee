// SPDX-License-Identifier: MIT
/// @file engine_state_io.hpp  Engine::save_state / load_state: the complete DEM state of a
/// dem::Engine in a checkpoint section "dem" (docs/checkpoint.md).
///
/// Saved: every per-particle array (including the last forces, which the next step's first half
/// kick uses, and the coupling inputs), ids and the next id, the pair and wall contact histories by
/// list slot, the clock and counters, and the neighbour-list state: the reference positions of the
/// last build (which decide the next rebuild) and the thread split of the force loop. The lists
/// themselves are rebuilt on load from those positions (the build is deterministic for any thread
/// count) and compared with a hash of the saved contact keys, so the restarted engine sums the same
/// contacts in the same order as the one that kept running.
#pragma once

#include <cfddem/core/checkpoint_archive.hpp>
#include <cfddem/dem/engine.hpp>

#include <string>
#include <type_traits>

namespace cfddem::dem {

namespace detail {
/// Hash of a list's contact keys in slot order (identifies the list and its slot order).
template <class List>
[[nodiscard]] std::uint64_t contact_keys_hash(const List& list) {
  checkpoint::ConfigHash h;
  for (const ContactKey& k : list.keys()) h.add(k.a).add(k.b);
  return h.add(static_cast<std::uint64_t>(list.keys().size())).value();
}
}  // namespace detail

/// "dem::Engine<contact law,rolling law>": the kind string of the section.
template <class Contact, class Rolling>
[[nodiscard]] std::string checkpoint_kind(const Engine<Contact, Rolling>&) {
  return "dem::Engine<" + std::string(Contact::name) + "," + std::string(Rolling::name) + ">";
}

/// Hash of what a saved DEM state is only valid with: dt, gravity, skin, the wall material and sort
/// interval, the scene's box and wall count, and every pair's contact constants (materials and law
/// parameters). Not the thread count: results are reproducible per thread count (engine.hpp).
template <class Contact, class Rolling>
[[nodiscard]] std::uint64_t config_hash(const Engine<Contact, Rolling>& e) {
  static_assert(std::is_trivially_copyable_v<contact::PairCoefficients>);
  const EngineParams& p = e.params();
  checkpoint::ConfigHash h;
  h.add(p.dt).add(p.gravity).add(p.skin).add(p.wall_type).add(p.reorder_every).add(p.max_contact_overlap);
  h.add(e.scene().domain.lo).add(e.scene().domain.hi).add(static_cast<std::int64_t>(e.walls().size()));
  const int nt = e.materials().type_count();
  h.add(nt);
  for (int a = 0; a < nt; ++a)
    for (int b = 0; b < nt; ++b) {
      const contact::PairCoefficients c = e.coefficients(a, b);
      h.add(std::as_bytes(std::span<const contact::PairCoefficients, 1>(&c, 1)));
    }
  return h.value();
}

template <class Contact, class Rolling>
void Engine<Contact, Rolling>::save_state(checkpoint::Writer& w) const {
  static_assert(std::is_trivially_copyable_v<History>, "a contact history must be trivially copyable to be checkpointed");
  w.begin_section("dem", checkpoint_kind(*this), config_hash(*this));
  w.put("particle_count", static_cast<std::int64_t>(p_.size()));
  w.put("next_id", p_.next_id());
  w.put("id", p_.id);
  w.put("type", p_.type);
  w.put("x", p_.x);
  w.put("v", p_.v);
  w.put("omega", p_.omega);
  w.put("force", p_.force);
  w.put("torque", p_.torque);
  w.put("radius", p_.radius);
  w.put("mass", p_.mass);
  w.put("inertia", p_.inertia);
  w.put("beta", p_.beta);
  w.put("fluid_velocity", p_.fluid_velocity);
  w.put("coupling_force", p_.coupling_force);
  w.put("coupling_torque", p_.coupling_torque);
  w.put("added_mass", p_.added_mass);
  w.put("asleep", p_.asleep);
  w.put("sleep_reference", p_.sleep_reference);
  w.put("sweep_x", p_.sweep_x);
  w.put("last_sweep", last_sweep_);
  w.put("sleep_counts", std::vector<std::int64_t>{sleep_counts_.slept, sleep_counts_.woken_contact,
                                                  sleep_counts_.woken_fluid, sleep_counts_.woken_moved});
  w.put("renew_pending", renew_pending_);
  w.put("time", time_);
  w.put("steps", steps_);
  w.put("evaluations", eval_);
  w.put("deleted", deleted_);
  w.put("rebuilds", rebuilds_);
  w.put("reorders", reorders_);
  w.put("last_reorder", last_reorder_);
  w.put("forces_valid", forces_valid_);
  w.put("coupled", coupled_);
  w.put("min_radius", min_radius_);
  w.put("row_cap", static_cast<std::uint64_t>(row_cap_));
  w.put("list_valid", list_valid_);
  w.put("x_build", x_build_);
  w.put("pair_keys_hash", detail::contact_keys_hash(list_));
  w.put("wall_keys_hash", detail::contact_keys_hash(wall_list_));
  w.put("history_bytes", static_cast<std::uint64_t>(sizeof(History)));
  std::vector<History> ph(static_cast<std::size_t>(pair_hist_.size())), wh(static_cast<std::size_t>(wall_hist_.size()));
  for (Index k = 0; k < pair_hist_.size(); ++k) ph[static_cast<std::size_t>(k)] = pair_hist_[k];
  for (Index k = 0; k < wall_hist_.size(); ++k) wh[static_cast<std::size_t>(k)] = wall_hist_[k];
  w.put("pair_history", ph);
  w.put("wall_history", wh);
  w.put("row_split", row_split_);
  w.put("split_threads", split_threads_);
  w.put("split_current", split_rebuild_ == rebuilds_);
  w.end_section();
}

template <class Contact, class Rolling>
void Engine<Contact, Rolling>::load_state(checkpoint::Reader& r) {
  r.open_section("dem", checkpoint_kind(*this), config_hash(*this));
  const std::string where = "checkpoint '" + r.source() + "', section 'dem'";
  ParticleSet p;
  const auto n = r.get<std::int64_t>("particle_count");
  const auto next = r.get<std::int64_t>("next_id");
  p.id = r.get_vector<std::int64_t>("id");
  p.type = r.get_vector<int>("type");
  r.get_field("x", p.x);
  r.get_field("v", p.v);
  r.get_field("omega", p.omega);
  r.get_field("force", p.force);
  r.get_field("torque", p.torque);
  r.get_field("radius", p.radius);
  r.get_field("mass", p.mass);
  r.get_field("inertia", p.inertia);
  r.get_field("beta", p.beta);
  r.get_field("fluid_velocity", p.fluid_velocity);
  r.get_field("coupling_force", p.coupling_force);
  r.get_field("coupling_torque", p.coupling_torque);
  r.get_field("added_mass", p.added_mass);
  p.asleep = r.get_vector<std::uint8_t>("asleep");
  r.get_field("sleep_reference", p.sleep_reference);
  r.get_field("sweep_x", p.sweep_x);
  const auto last_sweep = r.get<std::int64_t>("last_sweep");
  const std::vector<std::int64_t> sleep_counts = r.get_vector<std::int64_t>("sleep_counts");
  std::vector<std::int64_t> renew_pending = r.get_vector<std::int64_t>("renew_pending");
  if (sleep_counts.size() != 4) throw InvalidArgument("checkpoint '" + r.source() + "', section 'dem': sleep_counts holds " +
                                                      std::to_string(sleep_counts.size()) + " values, not 4");
  const auto un = static_cast<std::size_t>(n);
  const bool sizes_ok = n >= 0 && p.id.size() == un && p.type.size() == un && p.x.cols() == n && p.v.cols() == n &&
                        p.omega.cols() == n && p.force.cols() == n && p.torque.cols() == n && p.radius.size() == n &&
                        p.mass.size() == n && p.inertia.size() == n && p.beta.size() == n && p.fluid_velocity.cols() == n &&
                        p.coupling_force.cols() == n && p.coupling_torque.cols() == n && p.added_mass.size() == n &&
                        p.asleep.size() == un && p.sleep_reference.cols() == n && p.sweep_x.cols() == n;
  if (!sizes_ok) throw InvalidArgument(where + ": the per-particle arrays do not all hold particle_count = " + std::to_string(n) + " entries");
  for (const int t : p.type) materials_.check_type(t, where + ": particle type");
  p.reindex(next);
  const auto time = r.get<double>("time");
  const auto steps = r.get<std::int64_t>("steps");
  const auto eval = r.get<std::int64_t>("evaluations");
  const auto deleted = r.get<std::int64_t>("deleted");
  const auto rebuilds = r.get<std::int64_t>("rebuilds");
  const auto reorders = r.get<std::int64_t>("reorders");
  const auto last_reorder = r.get<std::int64_t>("last_reorder");
  const bool forces_valid = r.get<bool>("forces_valid");
  const bool coupled = r.get<bool>("coupled");
  std::vector<double> min_radius(static_cast<std::size_t>(materials_.type_count()));
  r.get_into("min_radius", std::span<double>(min_radius));
  const auto row_cap = r.get<std::uint64_t>("row_cap");
  const bool list_valid = r.get<bool>("list_valid");
  Vec3Field x_build;
  r.get_field("x_build", x_build);
  const auto pair_keys = r.get<std::uint64_t>("pair_keys_hash");
  const auto wall_keys = r.get<std::uint64_t>("wall_keys_hash");
  r.expect("history_bytes", static_cast<std::uint64_t>(sizeof(History)));
  const std::vector<History> ph = r.get_vector<History>("pair_history");
  const std::vector<History> wh = r.get_vector<History>("wall_history");
  std::vector<Index> row_split = r.get_vector<Index>("row_split");
  const int split_threads = r.get<int>("split_threads");
  const bool split_current = r.get<bool>("split_current");
  r.close_section();

  // Everything read and checked: now replace the state.
  p_ = std::move(p);
  time_ = time;
  steps_ = steps;
  eval_ = eval;
  deleted_ = deleted;
  rebuilds_ = rebuilds;
  reorders_ = reorders;
  last_reorder_ = last_reorder;
  coupled_ = coupled;
  last_sweep_ = last_sweep;
  sleep_counts_ = SleepCounts{0, sleep_counts[0], sleep_counts[1], sleep_counts[2], sleep_counts[3]};
  renew_pending_ = std::move(renew_pending);
  any_wake_ = 0;
  std::fill(wake_.begin(), wake_.end(), std::uint8_t{0});
  min_radius_ = std::move(min_radius);
  bool any = false;
  for (const double m : min_radius_) any = any || std::isfinite(m);
  limits_ = any ? compute_limits_(min_radius_) : TimeStepLimits{};
  row_cap_ = static_cast<std::size_t>(row_cap);
  fbuf_.clear();
  tbuf_.clear();
  invalidate_();
  pair_hist_ = PairHistory<History>(pair_hist_.zero());
  wall_hist_ = WallHistory<History>(wall_hist_.zero());
  x_build_.resize(3, 0);
  forces_valid_ = forces_valid;
  if (list_valid) {
    if (x_build.cols() != p_.size()) throw InvalidArgument(where + ": x_build has " + std::to_string(x_build.cols()) + " columns, not " + std::to_string(n));
    const std::span<const std::int64_t> ids(p_.id.data(), p_.id.size());
    list_.build(x_build, p_.radius, ids);
    wall_list_.build(x_build, p_.radius, ids, walls_.size(), params_.skin,
                     [this](int wi, const Vec3& q) { return walls_.gap(wi, q); });
    if (detail::contact_keys_hash(list_) != pair_keys || detail::contact_keys_hash(wall_list_) != wall_keys)
      throw InvalidArgument(where + ": the neighbour lists rebuilt from the saved reference positions differ from the saved "
                            "ones (another scene or skin than the run that wrote it)");
    pair_hist_.update(list_);
    wall_hist_.update(wall_list_);
    if (static_cast<Index>(ph.size()) != pair_hist_.size() || static_cast<Index>(wh.size()) != wall_hist_.size())
      throw InvalidArgument(where + ": " + std::to_string(ph.size()) + " pair and " + std::to_string(wh.size()) +
                            " wall histories for lists of " + std::to_string(pair_hist_.size()) + " and " +
                            std::to_string(wall_hist_.size()) + " contacts");
    for (Index k = 0; k < pair_hist_.size(); ++k) pair_hist_[k] = ph[static_cast<std::size_t>(k)];
    for (Index k = 0; k < wall_hist_.size(); ++k) wall_hist_[k] = wh[static_cast<std::size_t>(k)];
    x_build_ = std::move(x_build);
    list_valid_ = true;
    if (params_.sleep.enabled()) build_reverse_();
    const auto& off = list_.offsets();
    Index longest = 1;
    for (std::size_t i = 0; i + 1 < off.size(); ++i) longest = std::max(longest, off[i + 1] - off[i]);
    row_cap_ = std::max(row_cap_, static_cast<std::size_t>(longest));
  }
  row_split_ = std::move(row_split);
  far_end_.clear();  // recomputed from the rebuilt list and this split before the next force loop
  split_threads_ = split_threads;
  split_rebuild_ = split_current ? rebuilds_ : -1;
  // Written with resting beads, read with sleep off: they all wake, their held contacts continuing.
  if (!params_.sleep.enabled() && std::find(p_.asleep.begin(), p_.asleep.end(), std::uint8_t{1}) != p_.asleep.end()) {
    if (list_valid_) build_reverse_();
    for (Index i = 0; i < p_.size(); ++i)
      if (p_.asleep[static_cast<std::size_t>(i)]) renew_held_stamps_(i);
    for (Index i = 0; i < p_.size(); ++i)
      if (p_.asleep[static_cast<std::size_t>(i)]) sleep::wake(p_, i);
    renew_pending_.clear();
  }
}

}  // namespace cfddem::dem
