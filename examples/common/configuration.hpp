// SPDX-License-Identifier: MIT
// The examples' configuration layer: a schema of entries (key, default, unit, range or choices,
// description) and the effective configuration built from the built-in defaults, then a JSON file,
// then key=value overrides from the command line. Every value is checked against its entry (type,
// range, choices); an unknown key is an error naming the key and where it came from. The schema
// prints itself as the --help table, and the effective configuration is written as JSON into the
// run's folder so that a run can be repeated with --config.
//
// Needs nlohmann-json (Debian nlohmann-json3-dev).
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/validate.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace cfddem::examples {

using json = nlohmann::json;

/// One configuration entry.
struct Entry {
  enum class Kind { number, integer, boolean, choice, text };
  std::string key;
  Kind kind = Kind::number;
  json value;                        ///< default
  std::string unit;                  ///< SI unit ("-" for dimensionless)
  std::string help;
  double lo = -INFINITY, hi = INFINITY;
  Bound lo_bound = Bound::closed, hi_bound = Bound::closed;
  std::vector<std::string> choices;  ///< Kind::choice
};

class Configuration {
 public:
  explicit Configuration(std::string program) : program_(std::move(program)) {}

  // ---- schema ----
  Configuration& number(const std::string& key, double def, const std::string& unit, const std::string& help,
                        double lo = -INFINITY, Bound lb = Bound::closed, double hi = INFINITY, Bound hb = Bound::closed) {
    return add(Entry{key, Entry::Kind::number, def, unit, help, lo, hi, lb, hb, {}});
  }
  Configuration& integer(const std::string& key, long long def, const std::string& unit, const std::string& help,
                         double lo, double hi) {
    return add(Entry{key, Entry::Kind::integer, def, unit, help, lo, hi, Bound::closed, Bound::closed, {}});
  }
  Configuration& boolean(const std::string& key, bool def, const std::string& help) {
    return add(Entry{key, Entry::Kind::boolean, def, "-", help, -INFINITY, INFINITY, Bound::closed, Bound::closed, {}});
  }
  Configuration& choice(const std::string& key, const std::string& def, std::vector<std::string> choices,
                        const std::string& help) {
    return add(Entry{key, Entry::Kind::choice, def, "-", help, -INFINITY, INFINITY, Bound::closed, Bound::closed,
                     std::move(choices)});
  }
  Configuration& text(const std::string& key, const std::string& def, const std::string& help) {
    return add(Entry{key, Entry::Kind::text, def, "-", help, -INFINITY, INFINITY, Bound::closed, Bound::closed, {}});
  }

  // ---- values (every set goes through the entry's check) ----
  /// Sets @p key from @p v; @p origin names where it came from in error messages.
  void set(const std::string& key, const json& v, const std::string& origin) {
    Entry& e = entry_(key, origin);
    e.value = checked_(e, v, origin);
  }
  /// key=value from the command line: the value is read as JSON when it parses, else as a string.
  void apply_override(const std::string& kv) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InvalidArgument(program_ + ": '" + kv + "' is neither an option nor key=value (see --help)");
    const std::string key = kv.substr(0, eq), val = kv.substr(eq + 1);
    json v = json::parse(val, nullptr, false);
    set(key, v.is_discarded() ? json(val) : v, "the command line");
  }
  /// Every key of the JSON object in @p path.
  void merge_file(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw InvalidArgument(program_ + ": cannot read the configuration file " + path);
    json j = json::parse(f, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      throw InvalidArgument(program_ + ": " + path + " is not a JSON object of configuration entries");
    for (const auto& [k, v] : j.items()) set(k, v, path);
  }

  [[nodiscard]] double num(const std::string& key) const { return get_(key).value.get<double>(); }
  [[nodiscard]] long long integer_value(const std::string& key) const { return get_(key).value.get<long long>(); }
  [[nodiscard]] int int_value(const std::string& key) const { return static_cast<int>(integer_value(key)); }
  [[nodiscard]] bool flag(const std::string& key) const { return get_(key).value.get<bool>(); }
  [[nodiscard]] std::string str(const std::string& key) const { return get_(key).value.get<std::string>(); }
  [[nodiscard]] bool has(const std::string& key) const { return index_.count(key) != 0; }

  /// The effective configuration as one JSON object (key order of the schema).
  [[nodiscard]] json to_json() const {
    json j = json::object();
    for (const Entry& e : entries_) j[e.key] = e.value;
    return j;
  }
  /// The --help table: key, default, unit, range or choices, description.
  [[nodiscard]] std::string help_table() const {
    std::ostringstream o;
    std::size_t w = 0;
    for (const Entry& e : entries_) w = std::max(w, e.key.size());
    for (const Entry& e : entries_) {
      std::string range;
      if (e.kind == Entry::Kind::choice) {
        for (const auto& c : e.choices) range += (range.empty() ? "" : "|") + c;
      } else if (e.kind == Entry::Kind::number || e.kind == Entry::Kind::integer) {
        if (std::isfinite(e.lo) || std::isfinite(e.hi))
          range = std::string(e.lo_bound == Bound::closed ? "[" : "(") +
                  (std::isfinite(e.lo) ? cfddem::detail::format_value(e.lo) : "-inf") + ", " +
                  (std::isfinite(e.hi) ? cfddem::detail::format_value(e.hi) : "inf") +
                  (e.hi_bound == Bound::closed ? "]" : ")");
      } else if (e.kind == Entry::Kind::boolean) {
        range = "true|false";
      }
      o << "  " << e.key << std::string(w + 2 - e.key.size(), ' ') << e.help << "\n"
        << "  " << std::string(w + 2, ' ') << "default " << e.value.dump() << (e.unit == "-" ? "" : " " + e.unit)
        << (range.empty() ? "" : ", " + range) << "\n";
    }
    return o.str();
  }

 private:
  Configuration& add(Entry e) {
    require(index_.count(e.key) == 0, "Configuration", "entry " + e.key + " declared twice");
    e.value = checked_(e, e.value, "the built-in defaults");
    index_[e.key] = entries_.size();
    entries_.push_back(std::move(e));
    return *this;
  }
  Entry& entry_(const std::string& key, const std::string& origin) {
    const auto it = index_.find(key);
    if (it == index_.end()) {
      std::string near;
      for (const Entry& e : entries_)
        if (e.key.find(key) != std::string::npos || key.find(e.key) != std::string::npos) near += " " + e.key;
      throw InvalidArgument(program_ + ": unknown configuration entry '" + key + "' in " + origin +
                            (near.empty() ? "" : " (did you mean:" + near + "?)") + "; --help lists every entry");
    }
    return entries_[it->second];
  }
  [[nodiscard]] const Entry& get_(const std::string& key) const {
    const auto it = index_.find(key);
    require(it != index_.end(), "Configuration", "no entry " + key);
    return entries_[it->second];
  }
  [[nodiscard]] json checked_(const Entry& e, const json& v, const std::string& origin) const {
    const std::string where = program_ + ": " + e.key + " (from " + origin + ")";
    switch (e.kind) {
      case Entry::Kind::boolean:
        if (!v.is_boolean()) throw InvalidArgument(where + " = " + v.dump() + " must be true or false");
        return v;
      case Entry::Kind::choice: {
        const std::string s = v.is_string() ? v.get<std::string>() : v.dump();
        if (std::find(e.choices.begin(), e.choices.end(), s) == e.choices.end()) {
          std::string all;
          for (const auto& c : e.choices) all += (all.empty() ? "" : ", ") + c;
          throw InvalidArgument(where + " = " + s + " is not one of: " + all);
        }
        return json(s);
      }
      case Entry::Kind::text:
        if (!v.is_string()) throw InvalidArgument(where + " = " + v.dump() + " must be a string");
        return v;
      case Entry::Kind::integer: {
        if (!v.is_number() || std::floor(v.get<double>()) != v.get<double>())
          throw InvalidArgument(where + " = " + v.dump() + " must be a whole number");
        require_in_range(where, "value", v.get<double>(), e.unit == "-" ? "" : e.unit, e.lo, e.lo_bound, e.hi, e.hi_bound);
        return json(v.get<long long>());
      }
      case Entry::Kind::number:
      default: {
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          throw InvalidArgument(where + " = " + v.dump() + " must be a finite number" +
                                (e.unit == "-" ? "" : " [" + e.unit + "]"));
        require_in_range(where, "value", v.get<double>(), e.unit == "-" ? "" : e.unit, e.lo, e.lo_bound, e.hi, e.hi_bound);
        return json(v.get<double>());
      }
    }
  }

  std::string program_;
  std::vector<Entry> entries_;
  std::map<std::string, std::size_t> index_;
};

}  // namespace cfddem::examples
