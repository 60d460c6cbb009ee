// SPDX-License-Identifier: MIT
// The error messages the docs quote are the real ones: each case below triggers the error a page
// quotes and checks that the page shows the message the library actually throws (a quote ending in
// "..." may shorten it, but what it shows must be the message's exact start).
#include <catch2/catch.hpp>

#include <cfddem/dem.hpp>
#include <cfddem/geometry/duct_cavity.hpp>
#include <cfddem/models/drag/koch_hill_ladd.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string read_page(const std::string& name) {
  std::ifstream in(std::string(CFDDEM_SOURCE_DIR) + "/docs/" + name);
  REQUIRE(in.good());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Whitespace runs (line breaks in a wrapped quote) become one space.
std::string squeeze(const std::string& s) {
  std::string out;
  for (const char c : s) {
    const bool space = c == ' ' || c == '\n' || c == '\t';
    if (space && (out.empty() || out.back() == ' ')) continue;
    out.push_back(space ? ' ' : c);
  }
  return out;
}

/// Every `...` and "..." span of the page, whitespace squeezed.
std::vector<std::string> quotes(const std::string& page) {
  std::vector<std::string> q;
  for (const char delim : {'`', '"'}) {
    for (std::size_t a = page.find(delim); a != std::string::npos;) {
      const std::size_t b = page.find(delim, a + 1);
      if (b == std::string::npos) break;
      q.push_back(squeeze(page.substr(a + 1, b - a - 1)));
      a = page.find(delim, b + 1);
    }
  }
  return q;
}

/// True if some quote of the page is the message, or (ending in "...") the message's start.
bool page_quotes(const std::string& page, const std::string& message) {
  for (std::string q : quotes(page)) {
    bool shortened = false;
    if (q.size() > 3 && q.compare(q.size() - 3, 3, "...") == 0) {
      q = q.substr(0, q.size() - 3);
      while (!q.empty() && q.back() == ' ') q.pop_back();
      shortened = true;
    }
    if (q.size() < 30) continue;  // too short to be a quoted message
    if (q == message || (shortened && message.compare(0, q.size(), q) == 0)) return true;
  }
  return false;
}

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const cfddem::InvalidArgument& e) {
    return e.what();
  }
  FAIL("no InvalidArgument thrown");
  return {};
}

}  // namespace

using namespace cfddem;

TEST_CASE("docs/models.md quotes the real KochHillLadd parameter error", "[docs]") {
  const std::string msg = message_of([] {
    drag::KochHillLadd::Params p;
    p.eps_min = 0.0;
    p.validate();
  });
  INFO(msg);
  CHECK(page_quotes(read_page("models.md"), msg));
}

TEST_CASE("docs/dem.md quotes the real DEM time-step refusal", "[docs]") {
  const std::string msg = message_of([] {
    // docs/dem.md's example: glass beads of r = 0.7 mm (Y* = 3.3e8 Pa) at dt = 5e-6 s, above
    // 0.6 of their Rayleigh time 7.546e-6 s (docs/reference.md 11).
    const double y = youngs_modulus_for_self_effective(3.3e8, 0.23);
    const dem::MaterialTable mt({Material{2500, y, 0.23}}, dem::Interaction{0.69, 0.4, 0.0, 0.0});
    dem::EngineParams p;
    p.dt = 5e-6;
    p.skin = 7e-4;
    dem::Engine<dem::contact::HertzMindlin, dem::rolling::None> eng(geometry::duct_cavity(), mt, p);
    eng.add_particle(0, 7e-4, Vec3(0, -0.005, 0.02));
  });
  INFO(msg);
  CHECK(page_quotes(read_page("dem.md"), msg));
}

TEST_CASE("docs/ARCHITECTURE.md quotes the real restitution error", "[docs]") {
  const std::string msg = message_of([] {
    const Material glass{2500, 6.25e8, 0.23};
    const dem::MaterialTable mt({glass}, dem::Interaction{1.2, 0.4, 0.0, 0.0});
  });
  INFO(msg);
  CHECK(page_quotes(read_page("ARCHITECTURE.md"), msg));
}

TEST_CASE("the quote matcher refuses a message the page does not show", "[docs]") {
  // Guards the checker itself: a message changed by one character is not found.
  const std::string page = "throws `Engine: dt = 5e-06 s exceeds the limit by far, lower dt` and more";
  CHECK(page_quotes(page, "Engine: dt = 5e-06 s exceeds the limit by far, lower dt"));
  CHECK_FALSE(page_quotes(page, "Engine: dt = 6e-06 s exceeds the limit by far, lower dt"));
  CHECK(page_quotes("e.g. `KochHillLadd::Params: eps_min = 0 out of range ...`.",
                    "KochHillLadd::Params: eps_min = 0 out of range (0, 1); remedy"));
}
