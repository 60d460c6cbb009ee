// SPDX-License-Identifier: MIT
#include <cfddem/io/progress.hpp>

#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

using cfddem::io::Progress;

namespace {
std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) s += buf;
  return s;
}
int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }
}  // namespace

TEST_CASE("plain progress prints one line per 10 percent and one at the end", "[io][progress]") {
  std::FILE* f = std::tmpfile();  // not a terminal: plain lines
  REQUIRE(f != nullptr);
  Progress p("fill", 1000.0, f, 10.0);
  for (int i = 0; i <= 1000; ++i) p.update(i);
  p.update(1000);  // repeated completion prints nothing more
  const std::string out = read_all(f);
  std::fclose(f);
  // 0 %, 10 %, ..., 90 %, 100 %: eleven lines.
  CHECK(count_lines(out) == 11);
  CHECK(out.find("fill   0.0%") != std::string::npos);
  CHECK(out.find("fill 100.0%") != std::string::npos);
  CHECK(out.find("eta") != std::string::npos);
}

TEST_CASE("time formatting", "[io][progress]") {
  CHECK(Progress::format_seconds(3.44) == "3.4s");
  CHECK(Progress::format_seconds(123.0) == "2m03s");
  CHECK(Progress::format_seconds(3723.0) == "1h02m03s");
  CHECK(Progress::format_seconds(INFINITY) == "?");
}
