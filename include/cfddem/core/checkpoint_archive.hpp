// SPDX-License-Identifier: MIT
/// @file checkpoint_archive.hpp  The checkpoint container: a Writer and a Reader of named, typed,
/// checksummed sections (docs/checkpoint.md has the byte layout and the guarantee).
///
/// A checkpoint is one file: magic "CFDDEMCK", the format version, the library version, a table of
/// sections (name, the policy's kind string, its configuration hash, payload length, CRC-32), the
/// payloads, and a CRC-32 over everything before it. A payload is a sequence of records (name, type,
/// element size, count, bytes) read back in the order written, so every value is checked by name
/// and type. Own format rather than HDF5: the core library is header-only and should not make every
/// user link libhdf5 to restart a run; the records are flat arrays, so an HDF5 writer could be
/// added on top as an option for ParaView and h5py.
///
/// Every mismatch is a cfddem::InvalidArgument naming the file, the section and record, what was
/// expected and what was found: a short file, a flipped byte (section or file checksum), another
/// format version, a section or policy the program does not have, another configuration.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/core/validate.hpp>
#include <cfddem/core/version.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace cfddem::checkpoint {

/// Version of the byte layout (bumped on any change; a reader refuses every other version).
inline constexpr std::uint32_t format_version = 1;
/// The first eight bytes of every checkpoint.
inline constexpr std::array<char, 8> magic = {'C', 'F', 'D', 'D', 'E', 'M', 'C', 'K'};

/// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib's crc32): check value
/// crc32("123456789") = 0xCBF43926. @p crc continues a running checksum (0 to start). Slicing by 8
/// (eight tables, eight bytes per step; Intel's "slicing-by-8", Kounavis & Berry 2005): about 1 GB/s.
[[nodiscard]] inline std::uint32_t crc32(std::span<const std::uint8_t> data, std::uint32_t crc = 0) noexcept {
  static constexpr auto t = [] {
    std::array<std::array<std::uint32_t, 256>, 8> tab{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      tab[0][i] = c;
    }
    for (std::size_t k = 1; k < 8; ++k)
      for (std::size_t i = 0; i < 256; ++i) tab[k][i] = (tab[k - 1][i] >> 8) ^ tab[0][tab[k - 1][i] & 0xFFu];
    return tab;
  }();
  crc = ~crc;
  const std::uint8_t* p = data.data();
  std::size_t n = data.size();
  for (; n >= 8; p += 8, n -= 8) {
    std::uint32_t a, b;
    std::memcpy(&a, p, 4);  // little-endian host (static_assert below)
    std::memcpy(&b, p + 4, 4);
    a ^= crc;
    crc = t[7][a & 0xFFu] ^ t[6][(a >> 8) & 0xFFu] ^ t[5][(a >> 16) & 0xFFu] ^ t[4][a >> 24] ^ t[3][b & 0xFFu] ^
          t[2][(b >> 8) & 0xFFu] ^ t[1][(b >> 16) & 0xFFu] ^ t[0][b >> 24];
  }
  for (; n > 0; ++p, --n) crc = t[0][(crc ^ *p) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

/// FNV-1a 64-bit hash of a configuration: the values a saved state is only valid with (grid,
/// time steps, materials). Doubles enter by their bit pattern (a changed last digit is a change).
class ConfigHash {
 public:
  ConfigHash& add(std::span<const std::uint8_t> bytes) noexcept {
    for (const std::uint8_t b : bytes) h_ = (h_ ^ b) * 0x100000001b3ull;
    return *this;
  }
  template <class T>
    requires std::is_arithmetic_v<T> || std::is_enum_v<T>
  ConfigHash& add(T v) noexcept {
    return add(std::as_bytes(std::span<const T, 1>(&v, 1)));
  }
  ConfigHash& add(std::string_view s) noexcept {
    add(static_cast<std::uint64_t>(s.size()));
    return add(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()));
  }
  ConfigHash& add(const Vec3& v) noexcept { return add(v[0]).add(v[1]).add(v[2]); }
  ConfigHash& add(std::span<const std::byte> b) noexcept {
    return add(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(b.data()), b.size()));
  }
  [[nodiscard]] std::uint64_t value() const noexcept { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

/// Type code of a record (stored in the file; part of the format).
enum class RecordType : std::uint8_t { f64 = 1, i64 = 2, u64 = 3, i32 = 4, u8 = 5, raw = 6, text = 7 };

namespace detail {
template <class T>
constexpr RecordType record_type_of() {
  if constexpr (std::is_same_v<T, double>) return RecordType::f64;
  else if constexpr (std::is_same_v<T, std::int64_t> || (std::is_same_v<T, long long> && sizeof(T) == 8) ||
                     (std::is_same_v<T, long> && sizeof(T) == 8))
    return RecordType::i64;
  else if constexpr (std::is_same_v<T, std::uint64_t> || (std::is_same_v<T, unsigned long> && sizeof(T) == 8) ||
                     (std::is_same_v<T, unsigned long long> && sizeof(T) == 8))
    return RecordType::u64;
  else if constexpr (std::is_same_v<T, std::int32_t>) return RecordType::i32;
  else if constexpr (std::is_same_v<T, std::uint8_t> || std::is_same_v<T, bool>) return RecordType::u8;
  else return RecordType::raw;
}
inline const char* record_type_name(RecordType t) noexcept {
  switch (t) {
    case RecordType::f64: return "f64";
    case RecordType::i64: return "i64";
    case RecordType::u64: return "u64";
    case RecordType::i32: return "i32";
    case RecordType::u8: return "u8";
    case RecordType::raw: return "raw";
    case RecordType::text: return "text";
  }
  return "unknown";
}
inline std::string hex(std::uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof b, "0x%llx", static_cast<unsigned long long>(v));
  return b;
}
/// Little-endian byte buffer appends (the format is little-endian; the static_assert below refuses
/// other hosts rather than writing files they could not share).
static_assert(std::endian::native == std::endian::little, "cfddem checkpoints assume a little-endian host");
inline void append(std::vector<std::uint8_t>& out, const void* p, std::size_t n) {
  const auto* b = static_cast<const std::uint8_t*>(p);
  out.insert(out.end(), b, b + n);
}
template <class T>
void append_value(std::vector<std::uint8_t>& out, T v) {
  append(out, &v, sizeof v);
}
inline void append_string(std::vector<std::uint8_t>& out, std::string_view s) {
  append_value(out, static_cast<std::uint32_t>(s.size()));
  append(out, s.data(), s.size());
}
}  // namespace detail

/// Collects sections of records and writes them as one checkpoint file.
///
///     checkpoint::Writer w;
///     w.begin_section("dem", "engine<hertz_mindlin,none>", config_hash);
///     w.put("time", t);
///     w.put("x", std::span<const double>(x.data(), x.size()));
///     w.end_section();
///     w.write_file("run.ckpt");  // to run.ckpt.tmp, then renamed over run.ckpt
class Writer {
 public:
  /// Starts section @p name (unique in the file) of a policy described by @p kind (its type and
  /// policy names), valid with the configuration hash @p config_hash.
  void begin_section(std::string_view name, std::string_view kind, std::uint64_t config_hash) {
    if (open_) throw InvalidArgument("checkpoint::Writer: section '" + std::string(name) + "' begun inside section '" +
                                     sections_.back().name + "'");
    for (const auto& s : sections_)
      if (s.name == name) throw InvalidArgument("checkpoint::Writer: section '" + std::string(name) + "' written twice");
    sections_.push_back(Section{std::string(name), std::string(kind), config_hash, {}});
    open_ = true;
  }
  void end_section() {
    require(open_, "checkpoint::Writer", "end_section() without begin_section()");
    open_ = false;
  }
  /// One value (double, integers, bool).
  template <class T>
    requires std::is_arithmetic_v<T>
  void put(std::string_view name, T v) {
    put(name, std::span<const T>(&v, 1));
  }
  /// An array of trivially copyable elements (arithmetic types keep their type in the file, others
  /// are stored as raw bytes with their element size, which the reader checks).
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void put(std::string_view name, std::span<const T> v) {
    record_(name, detail::record_type_of<T>(), sizeof(T), v.size(), v.data());
  }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void put(std::string_view name, const std::vector<T>& v) {
    put(name, std::span<const T>(v.data(), v.size()));
  }
  void put(std::string_view name, const Vec3Field& f) { put(name, std::span<const double>(f.data(), static_cast<std::size_t>(f.size()))); }
  void put(std::string_view name, const ScalarField& f) { put(name, std::span<const double>(f.data(), static_cast<std::size_t>(f.size()))); }
  void put(std::string_view name, const Vec3& v) { put(name, std::span<const double>(v.data(), 3)); }
  void put_text(std::string_view name, std::string_view s) { record_(name, RecordType::text, 1, s.size(), s.data()); }

  /// The whole file image (tests; write_file streams the same bytes without this copy).
  [[nodiscard]] std::vector<std::uint8_t> bytes() const {
    std::vector<std::uint8_t> out = header_();
    for (const auto& s : sections_) detail::append(out, s.payload.data(), s.payload.size());
    detail::append_value(out, crc32(out));
    return out;
  }
  /// Writes the file to "<path>.tmp", flushes it to disk and renames it over @p path, so that a
  /// crash during the write leaves the previous checkpoint in place. Throws InvalidArgument when the
  /// file cannot be written (naming the path).
  void write_file(const std::filesystem::path& path) const {
    const std::vector<std::uint8_t> head = header_();
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw InvalidArgument("checkpoint: cannot open '" + tmp.string() + "' for writing");
    std::uint32_t crc = crc32(head);
    bool ok = std::fwrite(head.data(), 1, head.size(), f) == head.size();
    for (const auto& s : sections_) {
      crc = crc32(s.payload, crc);
      ok = ok && std::fwrite(s.payload.data(), 1, s.payload.size(), f) == s.payload.size();
    }
    ok = ok && std::fwrite(&crc, 1, 4, f) == 4 && std::fflush(f) == 0;
#if defined(__unix__) || defined(__APPLE__)
    ok = ok && ::fsync(::fileno(f)) == 0;
#endif
    ok = std::fclose(f) == 0 && ok;
    if (!ok) {
      std::remove(tmp.c_str());
      throw InvalidArgument("checkpoint: writing '" + tmp.string() + "' failed (disk full?); '" + path.string() +
                            "' was left as it was");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw InvalidArgument("checkpoint: cannot rename '" + tmp.string() + "' to '" + path.string() + "': " + ec.message());
  }

 private:
  struct Section {
    std::string name, kind;
    std::uint64_t config_hash;
    std::vector<std::uint8_t> payload;
  };
  std::vector<Section> sections_;
  bool open_ = false;

  /// Magic, versions and the section table (with each payload's CRC).
  std::vector<std::uint8_t> header_() const {
    require(!open_, "checkpoint::Writer", "section '" + (sections_.empty() ? std::string() : sections_.back().name) +
                                              "' not ended");
    std::vector<std::uint8_t> out;
    detail::append(out, magic.data(), magic.size());
    detail::append_value(out, format_version);
    detail::append_string(out, library_version);
    detail::append_value(out, static_cast<std::uint32_t>(sections_.size()));
    for (const auto& s : sections_) {
      detail::append_string(out, s.name);
      detail::append_string(out, s.kind);
      detail::append_value(out, s.config_hash);
      detail::append_value(out, static_cast<std::uint64_t>(s.payload.size()));
      detail::append_value(out, crc32(s.payload));
    }
    return out;
  }

  void record_(std::string_view name, RecordType type, std::size_t elem, std::size_t count, const void* data) {
    require(open_, "checkpoint::Writer", "record '" + std::string(name) + "' outside a section");
    auto& p = sections_.back().payload;
    detail::append_string(p, name);
    detail::append_value(p, static_cast<std::uint8_t>(type));
    detail::append_value(p, static_cast<std::uint32_t>(elem));
    detail::append_value(p, static_cast<std::uint64_t>(count));
    detail::append(p, data, elem * count);
  }
};

/// Reads a checkpoint written by Writer: the whole file is checked (length, magic, version, every
/// checksum) at construction, before any state is touched; then sections are opened by name and
/// their records read in order, each checked against the name, type and size the program expects.
class Reader {
 public:
  /// Reads and checks @p path. Throws InvalidArgument naming the path and the defect.
  explicit Reader(const std::filesystem::path& path) : source_(path.string()) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw InvalidArgument("checkpoint '" + source_ + "': cannot open the file");
    const std::streamoff size = in.tellg();
    data_.resize(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)));
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(data_.data()), static_cast<std::streamsize>(data_.size())))
      throw InvalidArgument("checkpoint '" + source_ + "': reading the file failed");
    parse_();
  }
  /// Checks an in-memory image (tests); @p source names it in messages.
  Reader(std::vector<std::uint8_t> image, std::string source) : source_(std::move(source)), data_(std::move(image)) { parse_(); }

  [[nodiscard]] const std::string& file_library_version() const noexcept { return file_library_; }
  /// "name:kind" of every section, in file order, separated by "; " (the composition that wrote it).
  [[nodiscard]] std::string composition() const {
    std::string s;
    for (const auto& e : sections_) s += (s.empty() ? "" : "; ") + e.name + ":" + e.kind;
    return s;
  }
  [[nodiscard]] bool has_section(std::string_view name) const noexcept {
    for (const auto& e : sections_)
      if (e.name == name) return true;
    return false;
  }

  /// Opens section @p name written by a policy of @p kind with configuration @p config_hash; throws
  /// when the file has no such section or it was written by another policy or configuration.
  void open_section(std::string_view name, std::string_view kind, std::uint64_t config_hash) {
    require(cur_ < 0, "checkpoint '" + source_ + "'", "section '" + std::string(name) + "' opened inside another");
    for (std::size_t i = 0; i < sections_.size(); ++i) {
      Section& s = sections_[i];
      if (s.name != name) continue;
      if (s.kind != kind)
        throw InvalidArgument("checkpoint '" + source_ + "': section '" + s.name + "' was written by '" + s.kind +
                              "', this program has '" + std::string(kind) + "' (wrong composition; file: " + composition() + ")");
      if (s.config_hash != config_hash)
        throw InvalidArgument("checkpoint '" + source_ + "': section '" + s.name + "' configuration hash " +
                              detail::hex(s.config_hash) + " in the file, " + detail::hex(config_hash) +
                              " in this program: its parameters, grid, scene or materials differ from the run that wrote it");
      if (s.opened) throw InvalidArgument("checkpoint '" + source_ + "': section '" + s.name + "' read twice");
      s.opened = true;
      cur_ = static_cast<long>(i);
      pos_ = s.offset;
      return;
    }
    throw InvalidArgument("checkpoint '" + source_ + "': no section '" + std::string(name) + "' (of '" + std::string(kind) +
                          "'); the file holds " + composition() + " (wrong composition)");
  }
  /// Opens section @p name whatever policy and configuration wrote it (a reader of part of its data,
  /// such as a bed loader); returns its kind. Throws when the file has no such section.
  std::string open_section_for_reading(std::string_view name) {
    for (const auto& e : sections_)
      if (e.name == name) {
        open_section(name, e.kind, e.config_hash);
        return e.kind;
      }
    throw InvalidArgument("checkpoint '" + source_ + "': no section '" + std::string(name) + "'; the file holds " +
                          composition());
  }
  /// Leaves the open section without reading its remaining records (see open_section_for_reading).
  void leave_section() {
    (void)current_("leave_section");
    cur_ = -1;
  }
  /// Closes the open section; throws if records are left (the file has state this program does not read).
  void close_section() {
    Section& s = current_("close_section");
    if (pos_ != s.offset + s.length) {
      const std::string next = peek_name_();
      throw InvalidArgument("checkpoint '" + source_ + "': section '" + s.name + "' has records this program does not read, from '" +
                            next + "' on");
    }
    cur_ = -1;
  }
  /// Throws unless every section of the file was read.
  void finish() const {
    for (const auto& s : sections_)
      if (!s.opened)
        throw InvalidArgument("checkpoint '" + source_ + "': section '" + s.name + "' (" + s.kind +
                              ") was not read by this program (wrong composition)");
  }

  /// One value.
  template <class T>
    requires std::is_arithmetic_v<T>
  [[nodiscard]] T get(std::string_view name) {
    T v{};
    get_into(name, std::span<T>(&v, 1));
    return v;
  }
  /// An array of any length.
  template <class T>
    requires std::is_trivially_copyable_v<T>
  [[nodiscard]] std::vector<T> get_vector(std::string_view name) {
    const Header h = header_<T>(name);
    std::vector<T> v(h.count);
    copy_(v.data(), h);
    return v;
  }
  /// An array of exactly out.size() elements.
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void get_into(std::string_view name, std::span<T> out) {
    const Header h = header_<T>(name);
    if (h.count != out.size())
      throw InvalidArgument("checkpoint '" + source_ + "': section '" + current_("get").name + "', record '" +
                            std::string(name) + "': " + std::to_string(h.count) + " elements in the file, " +
                            std::to_string(out.size()) + " expected");
    copy_(out.data(), h);
  }
  /// A Vec3Field of any column count.
  void get_field(std::string_view name, Vec3Field& f) {
    const std::vector<double> v = get_vector<double>(name);
    if (v.size() % 3 != 0)
      throw InvalidArgument("checkpoint '" + source_ + "': record '" + std::string(name) + "' holds " + std::to_string(v.size()) +
                            " values, not a multiple of 3");
    f.resize(3, static_cast<Index>(v.size() / 3));
    if (!v.empty()) std::memcpy(f.data(), v.data(), v.size() * sizeof(double));
  }
  void get_field(std::string_view name, ScalarField& f) {
    const std::vector<double> v = get_vector<double>(name);
    f.resize(static_cast<Index>(v.size()));
    if (!v.empty()) std::memcpy(f.data(), v.data(), v.size() * sizeof(double));
  }
  [[nodiscard]] Vec3 get_vec3(std::string_view name) {
    Vec3 v;
    get_into(name, std::span<double>(v.data(), 3));
    return v;
  }
  [[nodiscard]] std::string get_text(std::string_view name) {
    const Header h = header_raw_(name, RecordType::text, 1);
    std::string s(h.count, '\0');
    copy_(s.data(), h);
    return s;
  }
  /// Throws unless the next value, @p name, equals @p expected (a size or count the program fixed).
  template <class T>
  void expect(std::string_view name, T expected) {
    const T v = get<T>(name);
    if (v != expected)
      throw InvalidArgument("checkpoint '" + source_ + "': section '" + current_("expect").name + "', record '" +
                            std::string(name) + "' = " + std::to_string(v) + " in the file, " + std::to_string(expected) +
                            " in this program");
  }
  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  /// Name of the open section (for messages of the loaders).
  [[nodiscard]] const std::string& section_name() { return current_("section_name").name; }

 private:
  struct Section {
    std::string name, kind;
    std::uint64_t config_hash = 0, length = 0;
    std::uint32_t crc = 0;
    std::size_t offset = 0;
    bool opened = false;
  };
  struct Header {
    std::size_t count, bytes, data;
  };
  std::string source_, file_library_;
  std::vector<std::uint8_t> data_;
  std::vector<Section> sections_;
  long cur_ = -1;
  std::size_t pos_ = 0;

  [[noreturn]] void truncated_(std::string_view what, std::size_t need) const {
    throw InvalidArgument("checkpoint '" + source_ + "': truncated: " + std::string(what) + " needs " + std::to_string(need) +
                          " bytes, the file has " + std::to_string(data_.size()) + " (or a length field is corrupted)");
  }
  template <class T>
  T read_(std::size_t& at, std::string_view what) const {
    if (data_.size() < at + sizeof(T)) truncated_(what, at + sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  std::string read_string_(std::size_t& at, std::string_view what) const {
    const auto n = read_<std::uint32_t>(at, what);
    if (data_.size() < at + n) truncated_(what, at + n);
    std::string s(reinterpret_cast<const char*>(data_.data() + at), n);
    at += n;
    return s;
  }
  void parse_() {
    std::size_t at = 0;
    if (data_.size() < magic.size() + 4)
      throw InvalidArgument("checkpoint '" + source_ + "': truncated: " + std::to_string(data_.size()) +
                            " bytes, shorter than the 12-byte start of a checkpoint");
    if (std::memcmp(data_.data(), magic.data(), magic.size()) != 0)
      throw InvalidArgument("checkpoint '" + source_ + "': not a cfddem checkpoint (the file does not start with 'CFDDEMCK')");
    at = magic.size();
    const auto version = read_<std::uint32_t>(at, "the format version");
    if (version != format_version)
      throw InvalidArgument("checkpoint '" + source_ + "': format version " + std::to_string(version) +
                            " in the file, this library (cfddem " + std::string(library_version) + ") reads version " +
                            std::to_string(format_version) + " only");
    file_library_ = read_string_(at, "the library version");
    const auto ns = read_<std::uint32_t>(at, "the section count");
    if (ns > 4096) throw InvalidArgument("checkpoint '" + source_ + "': corrupted: section count " + std::to_string(ns));
    sections_.resize(ns);
    for (auto& s : sections_) {
      s.name = read_string_(at, "the section table");
      s.kind = read_string_(at, "the section table");
      s.config_hash = read_<std::uint64_t>(at, "the section table");
      s.length = read_<std::uint64_t>(at, "the section table");
      s.crc = read_<std::uint32_t>(at, "the section table");
    }
    for (auto& s : sections_) {
      s.offset = at;
      if (s.length > data_.size() || data_.size() - at < s.length)
        truncated_("section '" + s.name + "' (" + std::to_string(s.length) + " bytes)", at + s.length);
      at += s.length;
    }
    if (data_.size() < at + 4) truncated_("the file checksum", at + 4);
    if (data_.size() > at + 4)
      throw InvalidArgument("checkpoint '" + source_ + "': corrupted: " + std::to_string(data_.size() - at - 4) +
                            " bytes after the end of the last section");
    for (const auto& s : sections_) {
      const std::uint32_t c = crc32(std::span<const std::uint8_t>(data_.data() + s.offset, s.length));
      if (c != s.crc)
        throw InvalidArgument("checkpoint '" + source_ + "': corrupted: section '" + s.name + "' checksum " + detail::hex(c) +
                              ", the table says " + detail::hex(s.crc));
    }
    std::uint32_t stored;
    std::memcpy(&stored, data_.data() + at, 4);
    const std::uint32_t c = crc32(std::span<const std::uint8_t>(data_.data(), at));
    if (c != stored)
      throw InvalidArgument("checkpoint '" + source_ + "': corrupted: file checksum " + detail::hex(c) + ", stored " +
                            detail::hex(stored) + " (the header or section table was changed)");
  }
  Section& current_(std::string_view op) {
    if (cur_ < 0) throw InvalidArgument("checkpoint '" + source_ + "': " + std::string(op) + " outside a section");
    return sections_[static_cast<std::size_t>(cur_)];
  }
  std::string peek_name_() {
    std::size_t at = pos_;
    return read_string_(at, "a record name");
  }
  template <class T>
  Header header_(std::string_view name) {
    return header_raw_(name, detail::record_type_of<T>(), sizeof(T));
  }
  Header header_raw_(std::string_view name, RecordType type, std::size_t elem) {
    Section& s = current_("reading '" + std::string(name) + "'");
    const std::size_t end = s.offset + s.length;
    const std::string where = "checkpoint '" + source_ + "': section '" + s.name + "'";
    if (pos_ >= end)
      throw InvalidArgument(where + ": record '" + std::string(name) + "' expected, the section ends (written by a program with less state)");
    std::size_t at = pos_;
    const std::string found = read_string_(at, "a record");
    if (found != name)
      throw InvalidArgument(where + ": record '" + std::string(name) + "' expected, found '" + found + "'");
    const auto t = static_cast<RecordType>(read_<std::uint8_t>(at, "a record"));
    const auto e = read_<std::uint32_t>(at, "a record");
    const auto n = read_<std::uint64_t>(at, "a record");
    if (t != type || e != elem)
      throw InvalidArgument(where + ", record '" + std::string(name) + "': type " + detail::record_type_name(t) + " of " +
                            std::to_string(e) + " bytes in the file, " + detail::record_type_name(type) + " of " +
                            std::to_string(elem) + " bytes expected");
    if (e != 0 && n > (end - at) / e)
      throw InvalidArgument(where + ", record '" + std::string(name) + "': " + std::to_string(n) +
                            " elements do not fit in the section (corrupted)");
    pos_ = at + static_cast<std::size_t>(n) * e;
    return Header{static_cast<std::size_t>(n), static_cast<std::size_t>(n) * e, at};
  }
  void copy_(void* out, const Header& h) const {
    if (h.bytes) std::memcpy(out, data_.data() + h.data, h.bytes);
  }
};

/// A part whose state can be checkpointed: writes its section(s) and reads them back.
template <class T>
concept Checkpointable = requires(const T ct, T t, Writer& w, Reader& r) {
  { ct.save_state(w) };  // appends its section(s) to w
  { t.load_state(r) };   // reads them back (throws InvalidArgument on any mismatch)
};

}  // namespace cfddem::checkpoint
