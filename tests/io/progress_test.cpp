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

TEST_CASE("the ETA of a restarted run counts only the progress since its start", "[io][progress]") {
  // 20 s to 20.5 s of a 22 s run in 60 s of wall time: 1.5 s left at 0.5 s per minute = 180 s;
  // counted from 0 it would say 60 x 1.5 / 20.5 = 4.4 s.
  CHECK_THAT(Progress::eta_seconds(60.0, 20.5 / 22.0, 20.0 / 22.0), Catch::Matchers::WithinRel(180.0, 1e-12));
  CHECK_THAT(Progress::eta_seconds(60.0, 20.5 / 22.0), Catch::Matchers::WithinRel(60.0 * 1.5 / 20.5, 1e-12));
  CHECK(Progress::eta_seconds(60.0, 0.5, 0.5) == INFINITY);  // nothing done since the start
}

TEST_CASE("time formatting", "[io][progress]") {
  CHECK(Progress::format_seconds(3.44) == "3.4s");
  CHECK(Progress::format_seconds(123.0) == "2m03s");
  CHECK(Progress::format_seconds(3723.0) == "1h02m03s");
  CHECK(Progress::format_seconds(INFINITY) == "?");
}
