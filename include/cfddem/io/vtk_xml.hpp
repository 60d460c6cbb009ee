// SPDX-License-Identifier: MIT
/// @file vtk_xml.hpp  The pieces of VTK's XML file format (docs/output.md) the particle and grid
/// writers share: named arrays, and DataArray elements in three encodings,
///  - ascii: numbers as text (17 significant digits, so values read back exactly);
///  - base64: inline binary, each array a UInt64 byte count and the raw little-endian values,
///    base64-encoded together (about 1.33 bytes per byte);
///  - appended: raw binary in one <AppendedData encoding="raw"> block at the end of the file, each
///    array a UInt64 byte count and its values, found by its offset (the smallest and fastest).
/// Not compressed: VTK's compressed arrays need zlib, a link dependency this header-only library
/// does not impose on its users; appended raw files are about a third of the ASCII ones.
#pragma once

#include <cfddem/core/error.hpp>
#include <cfddem/core/types.hpp>
#include <cfddem/io/named_array.hpp>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace cfddem::io {

/// How a VTK XML file stores its arrays (file comment).
enum class VtkEncoding { ascii, base64, appended };

/// "ascii", "base64" or "appended" (for configurations); throws InvalidArgument naming the choices.
[[nodiscard]] inline VtkEncoding vtk_encoding(std::string_view s) {
  if (s == "ascii") return VtkEncoding::ascii;
  if (s == "base64") return VtkEncoding::base64;
  if (s == "appended") return VtkEncoding::appended;
  throw InvalidArgument("vtk_encoding: '" + std::string(s) + "' is not one of: ascii, base64, appended");
}

namespace detail {

/// Base64 (RFC 4648) of @p n bytes at @p p, appended to @p out.
inline void base64_append(std::string& out, const unsigned char* p, std::size_t n) {
  static constexpr char tab[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    const std::uint32_t v = (std::uint32_t{p[i]} << 16) | (std::uint32_t{p[i + 1]} << 8) | p[i + 2];
    out += tab[(v >> 18) & 63];
    out += tab[(v >> 12) & 63];
    out += tab[(v >> 6) & 63];
    out += tab[v & 63];
  }
  if (i < n) {
    std::uint32_t v = std::uint32_t{p[i]} << 16;
    if (i + 1 < n) v |= std::uint32_t{p[i + 1]} << 8;
    out += tab[(v >> 18) & 63];
    out += tab[(v >> 12) & 63];
    out += i + 1 < n ? tab[(v >> 6) & 63] : '=';
    out += '=';
  }
}

template <class T>
constexpr const char* vtk_type_name() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  else if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
  else if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
  else if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
}

/// One VTK XML file being written: the caller writes the elements with line() and array(), then
/// close() adds the appended block (if any) and the closing tag, and checks for write errors.
class VtkXmlFile {
 public:
  VtkXmlFile(const std::string& path, const char* type, VtkEncoding enc, std::string who)
      : f_(std::fopen(path.c_str(), "wb")), path_(path), enc_(enc), who_(std::move(who)) {
    if (f_ == nullptr) throw InvalidArgument(who_ + ": cannot open '" + path + "' for writing");
    static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big);
    std::fprintf(f_, "<?xml version=\"1.0\"?>\n<VTKFile type=\"%s\" version=\"1.0\" byte_order=\"%s\" header_type=\"UInt64\">\n",
                 type, std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian");
  }
  VtkXmlFile(const VtkXmlFile&) = delete;
  VtkXmlFile& operator=(const VtkXmlFile&) = delete;
  ~VtkXmlFile() {
    if (f_) std::fclose(f_);
  }
  void line(const std::string& s) {
    std::fputs(s.c_str(), f_);
    std::fputc('\n', f_);
  }
  /// A DataArray of @p data (components values per tuple) named @p name ("" for none), indented by @p indent.
  template <class T>
  void array(const std::string& name, int components, std::span<const T> data, int indent = 8) {
    std::string head(static_cast<std::size_t>(indent), ' ');
    head += "<DataArray type=\"";
    head += vtk_type_name<T>();
    head += "\"";
    if (!name.empty()) head += " Name=\"" + name + "\"";
    if (components != 1) head += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    const std::uint64_t bytes = data.size() * sizeof(T);
    if (enc_ == VtkEncoding::appended) {
      std::fprintf(f_, "%s format=\"appended\" offset=\"%llu\"/>\n", head.c_str(),
                   static_cast<unsigned long long>(appended_.size()));
      appended_.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
      appended_.append(reinterpret_cast<const char*>(data.data()), bytes);
      return;
    }
    if (enc_ == VtkEncoding::base64) {
      std::fprintf(f_, "%s format=\"binary\">\n", head.c_str());
      std::string raw(sizeof bytes + bytes, '\0');
      std::memcpy(raw.data(), &bytes, sizeof bytes);
      if (bytes > 0) std::memcpy(raw.data() + sizeof bytes, data.data(), bytes);
      std::string b64;
      base64_append(b64, reinterpret_cast<const unsigned char*>(raw.data()), raw.size());
      std::fputs(b64.c_str(), f_);
      std::fputc('\n', f_);
    } else {
      std::fprintf(f_, "%s format=\"ascii\">\n", head.c_str());
      const std::size_t per_line = components > 0 ? static_cast<std::size_t>(components) : 1;
      for (std::size_t i = 0; i < data.size(); ++i) {
        if constexpr (std::is_same_v<T, double>) std::fprintf(f_, "%.16e", data[i]);
        else std::fprintf(f_, "%lld", static_cast<long long>(data[i]));
        std::fputc((i + 1) % per_line == 0 ? '\n' : ' ', f_);
      }
    }
    std::fprintf(f_, "%*s</DataArray>\n", indent, "");
  }
  /// Writes the appended block and the closing tag; throws InvalidArgument on a write error.
  void close() {
    if (enc_ == VtkEncoding::appended) {
      std::fputs("  <AppendedData encoding=\"raw\">\n   _", f_);
      std::fwrite(appended_.data(), 1, appended_.size(), f_);
      std::fputs("\n  </AppendedData>\n", f_);
    }
    std::fputs("</VTKFile>\n", f_);
    const bool ok = std::ferror(f_) == 0;
    const int rc = std::fclose(f_);
    f_ = nullptr;
    if (rc != 0 || !ok) throw InvalidArgument(who_ + ": error writing '" + path_ + "'");
  }

 private:
  std::FILE* f_;
  std::string path_;
  VtkEncoding enc_;
  std::string who_;
  std::string appended_;
};

}  // namespace detail
}  // namespace cfddem::io
