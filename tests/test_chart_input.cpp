#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/chart.hpp"
#include "test_support.hpp"

using namespace starfish;

// Bad chart files, one test case per class of defect (docs/robustness.md, Charts). Every message is
// checked word for word.
namespace {

const std::string kGrid2x2 = "1 1\n1 1\n";

// The first diagnostic of a chart text that must not load.
Diagnostic firstError(const std::string& text) {
  Diagnostics d;
  const auto chart = Chart::parse(text, "c.grid", d);
  CHECK_FALSE(chart.has_value());
  REQUIRE_FALSE(d.all().empty());
  return d.all().front();
}

std::string firstErrorText(const std::string& text) { return firstError(text).str(); }

bool loads(const std::string& text) {
  Diagnostics d;
  return Chart::parse(text, "c.grid", d).has_value();
}

}  // namespace

TEST_SUITE("test_chart_input") {
  TEST_CASE("cell size: 0.01 m to 10 km, so that no ray march crawls") {
    CHECK(firstErrorText("# cell_m 1e-9 rows 2 cols 2\n" + kGrid2x2) == "c.grid:1: cell_m '1e-9' is outside 0.01..10000 m");
    CHECK(firstErrorText("# cell_m 0.001 rows 2 cols 2\n" + kGrid2x2) == "c.grid:1: cell_m '0.001' is outside 0.01..10000 m");
    CHECK(firstErrorText("# cell_m -5 rows 2 cols 2\n" + kGrid2x2) == "c.grid:1: cell_m '-5' is outside 0.01..10000 m");
    CHECK(firstErrorText("# cell_m 0 rows 2 cols 2\n" + kGrid2x2) == "c.grid:1: cell_m '0' is outside 0.01..10000 m");
    CHECK(firstErrorText("# cell_m 20000 rows 2 cols 2\n" + kGrid2x2) == "c.grid:1: cell_m '20000' is outside 0.01..10000 m");
    CHECK(loads("# cell_m 0.01 rows 2 cols 2\n" + kGrid2x2));
    CHECK(loads("# cell_m 10000 rows 2 cols 2\n" + kGrid2x2));
  }

  TEST_CASE("grid size: rows and cols whole numbers 2..100000, at most 1e7 cells, within the local frame") {
    CHECK(firstErrorText("# cell_m 10 rows 2.5 cols 2\n" + kGrid2x2) == "c.grid:1: rows '2.5' is not a whole number");
    CHECK(firstErrorText("# cell_m 10 rows 2 cols 1e308\n" + kGrid2x2) == "c.grid:1: cols '1e308' is outside 2..100000");
    CHECK(firstErrorText("# cell_m 10 rows 1 cols 2\n1 1\n") == "c.grid:1: rows '1' is outside 2..100000");
    CHECK(firstErrorText("# cell_m 10 rows -3 cols 2\n" + kGrid2x2) == "c.grid:1: rows '-3' is outside 2..100000");
    CHECK(firstErrorText("# cell_m 1 rows 5000\n# cols 5000\n1 1\n") ==
          "c.grid:2: rows 5000 x cols 5000 = 25000000 cells, more than the 10000000 (40 MB of depths) a chart may have");
    CHECK(firstErrorText("# cell_m 10000 rows 2000 cols 2\n1 1\n") ==
          "c.grid:1: the grid reaches x = 19990000 m (origin_x_m + (rows - 1) * cell_m), beyond the local frame's 1e+07 m");
    CHECK(firstErrorText("# cell_m 10 rows 2 cols 2\n# origin_y_m 9999995\n" + kGrid2x2) ==
          "c.grid:2: the grid reaches y = 10000005 m (origin_y_m + (cols - 1) * cell_m), beyond the local frame's 1e+07 m");
    // A header that claims a big grid, then one row: an error, not the big grid's memory.
    CHECK(firstErrorText("# cell_m 1 rows 3000 cols 3000\n" + std::string(6000, ' ').replace(0, 1, "1") + "\n") ==
          "c.grid:2: row 0 has 1 values, expected 3000");
  }

  TEST_CASE("every header value must be a finite number: NaN and infinities name the key") {
    for (const std::string key : {"datum_lat", "datum_lon", "cell_m", "rows", "cols", "origin_x_m", "origin_y_m"})
      for (const std::string value : {"nan", "inf", "-inf", "1e999"}) {
        CAPTURE(key);
        CAPTURE(value);
        // Line 1 gives the grid's keys but the one under test, line 2 that key.
        std::string grid_keys;
        for (const auto& [name, given] : {std::pair<std::string, std::string>{"cell_m", "10"}, {"rows", "2"}, {"cols", "2"}})
          if (name != key) grid_keys += " " + name + " " + given;
        CHECK(firstErrorText("#" + grid_keys + "\n# " + key + " " + value + "\n" + kGrid2x2) ==
              "c.grid:2: " + key + " '" + value + "' is not a finite number");
      }
    CHECK(firstErrorText("# cell_m nan rows 2 cols 2\n" + kGrid2x2) == "c.grid:1: cell_m 'nan' is not a finite number");
    CHECK(firstErrorText("# cell_m 10 rows inf cols 2\n" + kGrid2x2) == "c.grid:1: rows 'inf' is not a finite number");
    CHECK(firstErrorText("# cell_m 10 rows 2 cols 2\n# datum_lat north\n" + kGrid2x2) ==
          "c.grid:2: datum_lat 'north' is not a number");
  }

  TEST_CASE("datum and origin ranges: latitude, longitude, +-1e7 m") {
    const std::string header = "# cell_m 10 rows 2 cols 2\n";
    CHECK(firstErrorText(header + "# datum_lat 91 datum_lon 0\n" + kGrid2x2) == "c.grid:2: datum_lat '91' is outside -90..90 deg");
    CHECK(firstErrorText(header + "# datum_lat -90.5\n" + kGrid2x2) == "c.grid:2: datum_lat '-90.5' is outside -90..90 deg");
    CHECK(firstErrorText(header + "# datum_lon 180.1\n" + kGrid2x2) == "c.grid:2: datum_lon '180.1' is outside -180..180 deg");
    CHECK(firstErrorText(header + "# origin_x_m 1e308\n" + kGrid2x2) == "c.grid:2: origin_x_m '1e308' is outside -1e+07..1e+07 m");
    CHECK(firstErrorText(header + "# origin_y_m -2e7\n" + kGrid2x2) == "c.grid:2: origin_y_m '-2e7' is outside -1e+07..1e+07 m");
    CHECK(loads(header + "# datum_lat -90 datum_lon 180\n# origin_x_m -1e7 origin_y_m 0\n" + kGrid2x2));
  }

  TEST_CASE("header lines: duplicate, unknown and value-less keys, keys after the grid; comments pass") {
    CHECK(firstErrorText("# cell_m 10 rows 2 cols 2\n# cell_m 20\n" + kGrid2x2) ==
          "c.grid:2: duplicate header key 'cell_m' (first on line 1)");
    CHECK(firstErrorText("# cell_m 10 rows 2 cols 2 rows 3\n" + kGrid2x2) == "c.grid:1: duplicate header key 'rows' (first on line 1)");
    CHECK(firstErrorText("# cell_m 10 rows 2 cols 2 colour red\n" + kGrid2x2) ==
          "c.grid:1: unknown header key 'colour' (the keys are datum_lat, datum_lon, cell_m, rows, cols, origin_x_m, origin_y_m)");
    CHECK(firstErrorText("# cell_m 10 rows 2 cols\n" + kGrid2x2) == "c.grid:1: header key 'cols' has no value");
    CHECK(firstErrorText("# cell_m 10 rows 2 cols 2\n1 1\n# cols 3\n1 1 1\n") ==
          "c.grid:3: header line after the first grid row (line 2): the header comes first");
    // One error a line, at most 20 in all: a file of bad lines is not an unbounded list of errors.
    CHECK(firstErrorText("# cell_m 10 rows 2 cols 2 colour red cell_m x\n" + kGrid2x2) ==
          "c.grid:1: unknown header key 'colour' (the keys are datum_lat, datum_lon, cell_m, rows, cols, origin_x_m, origin_y_m)");
    std::string bad_lines;
    for (int i = 0; i < 30; ++i) bad_lines += "# datum_lat x datum_lon y\n";
    Diagnostics d;
    CHECK_FALSE(Chart::parse(bad_lines + "# cell_m 10 rows 2 cols 2\n" + kGrid2x2, "c.grid", d));
    REQUIRE(d.all().size() == 21);
    CHECK(d.all()[19].str() == "c.grid:20: datum_lat 'x' is not a number");
    CHECK(d.all()[20].str() == "c.grid:20: stopped after 20 errors; the rest of the chart is not read");
    // A '#' line that does not start with a key is a comment, anywhere; the shipped headers' form.
    CHECK(loads("# source: a survey, rows south to north\n#cell_m 10 rows 2 cols 2\n# made by hand\n1 1\n# x\n1 1\n"));
  }

  TEST_CASE("a grid row before the header names the missing keys") {
    CHECK(firstErrorText("1 2\n") ==
          "c.grid:1: missing header keys cell_m, rows, cols before the first grid row (expected '# cell_m C rows R cols N')");
    CHECK(firstErrorText("# cell_m 10 rows 2\n" + kGrid2x2) ==
          "c.grid:2: missing header key cols before the first grid row (expected '# cell_m C rows R cols N')");
  }

  TEST_CASE("an empty chart says it is empty, for the file (line 0)") {
    for (const std::string& text : {std::string(), std::string("\n  \r\n\t\n")}) {
      const Diagnostic e = firstError(text);
      CHECK(e.line == 0);
      CHECK(e.message == "the chart is empty");
    }
    const Diagnostic header_only = firstError("# source nothing\n# cell_m 10 rows 2 cols 2\n");
    CHECK(header_only.line == 0);
    CHECK(header_only.message == "the chart is empty: no grid rows after its header");
  }

  TEST_CASE("grid rows: bad depths keep their row and column; counts of rows and values") {
    const std::string header = "# cell_m 10 rows 2 cols 2\n";
    CHECK(firstErrorText(header + "1 x\n3 4\n") == "c.grid:2: row 0 column 1: bad depth 'x' (expected -1000..12000 m or nan)");
    CHECK(firstErrorText(header + "1 1\n12001 1\n") == "c.grid:3: row 1 column 0: bad depth '12001' (expected -1000..12000 m or nan)");
    CHECK(firstErrorText(header + "1 1\n1 inf\n") == "c.grid:3: row 1 column 1: bad depth 'inf' (expected -1000..12000 m or nan)");
    CHECK(firstErrorText(header + "1 1\n1 " + std::string(100, '9') + "\n") ==
          "c.grid:3: row 1 column 1: bad depth '" + std::string(40, '9') + "...' (100 characters) (expected -1000..12000 m or nan)");
    CHECK(firstErrorText(header + "1 2\n3\n") == "c.grid:3: row 1 has 1 values, expected 2");
    CHECK(firstErrorText(header + "1 2\n3 4\n5 6\n") == "c.grid:4: more than 2 grid rows");
    CHECK(firstErrorText(header + "1 2\n") == "c.grid:2: expected 2 grid rows, found 1");
    CHECK(loads(header + "nan NaN\n-1000 12000\n"));
  }

  TEST_CASE("forbidden zones: finite vertices within the frame, bounded count, a simple polygon, a unique name") {
    const std::string header = "# cell_m 10 rows 2 cols 2\n";
    CHECK(firstErrorText(header + "# forbidden z nan,0 1,0 1,1\n" + kGrid2x2) ==
          "c.grid:2: forbidden zone 'z': bad vertex 'nan,0' (expected X,Y)");
    CHECK(firstErrorText(header + "# forbidden z 0,0 1e999,0 1,1\n" + kGrid2x2) ==
          "c.grid:2: forbidden zone 'z': bad vertex '1e999,0' (expected X,Y)");
    CHECK(firstErrorText(header + "# forbidden z 0,0 1e308,0 1,1\n" + kGrid2x2) ==
          "c.grid:2: forbidden zone 'z': vertex 2 (1e+308,0) is outside -1e+07..1e+07 m");
    CHECK(firstErrorText(header + "# forbidden z 0,0 1,1\n" + kGrid2x2) == "c.grid:2: forbidden zone 'z': needs at least 3 vertices");
    CHECK(firstErrorText(header + "# forbidden z 0,0 1,1 1,0 0,1\n" + kGrid2x2) ==
          "c.grid:2: forbidden zone 'z' has crossing edges (1 and 3)");
    CHECK(firstErrorText(header + "#forbidden\n" + kGrid2x2) ==
          "c.grid:2: forbidden zone without a name (expected '# forbidden NAME X,Y X,Y X,Y ...')");
    CHECK(firstErrorText(header + "# forbidden z 0,0 1,0 1,1\n# forbidden z 5,5 6,5 6,6\n" + kGrid2x2) ==
          "c.grid:3: duplicate forbidden zone 'z' (first on line 2)");
    std::string many;
    for (int i = 0; i < 9999; ++i) many.append(" ").append(std::to_string(i)).append(",0");
    CHECK(firstErrorText(header + "# forbidden a 0,0 1,0 1,1\n# forbidden b" + many + "\n" + kGrid2x2) ==
          "c.grid:3: forbidden zone 'b' has 9999 vertices, more than the 10000 a chart's zones may have in all (3 used by "
          "the zones before it)");
  }

  TEST_CASE("depths at any position: outside the grid, NaN or huge, is unknown") {
    const Chart chart(3, 3, 10, -10, -10, std::vector<float>(9, 20.0f));
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    for (double x : {1e308, -1e308, kInf, -kInf, kNaN, 1e10}) {
      CAPTURE(x);
      CHECK(std::isnan(chart.depthAt(x, 0)));
      CHECK(std::isnan(chart.depthAt(0, x)));
      const double origin[3] = {x, 0, -5};
      const double down[3] = {0, 0, -1};
      CHECK_FALSE(chart.raySeabed(origin, down, 100).has_value());
      const double centre[3] = {0, 0, -5};
      const double direction[3] = {x, 0, -1};
      CHECK_FALSE(chart.raySeabed(centre, direction, 100).has_value());
    }
    CHECK(chart.depthAt(0, 0) == doctest::Approx(20));
  }

  TEST_CASE("the ray march ends: off the grid, with an infinite range, on a tiny cell") {
    std::vector<float> depths(100 * 100, 50.0f);
    for (int r = 50; r < 52; ++r)
      for (int c = 0; c < 100; ++c) depths[static_cast<std::size_t>(r) * 100 + c] = 5.0f;  // a 2-cell wall
    const Chart chart(100, 100, 1.0, 0, 0, depths);
    const double inf = std::numeric_limits<double>::infinity();
    const double north[3] = {1, 0, 0}, south[3] = {-1, 0, 0}, up[3] = {0, 0, 1};
    // From off the grid the march starts where the ray comes over it; the wall's slope from 50 m
    // at x = 49 to 5 m at x = 50 is 10 m deep at x = 49 + 40/45.
    const double outside[3] = {-100, 50, -10};
    const auto hit = chart.raySeabed(outside, north, inf);
    REQUIRE(hit);
    CHECK(*hit == doctest::Approx(149 + 40.0 / 45).epsilon(1e-6));
    // Away from the grid, or up into the sky, with no end to the range: nothing, at once.
    CHECK_FALSE(chart.raySeabed(outside, south, inf));
    const double over[3] = {10, 10, -10};
    CHECK_FALSE(chart.raySeabed(over, up, inf));
    // A cell of 1e-9 m, as a chart file could once have: rays of any range end.
    const Chart tiny(2, 2, 1e-9, 0, 0, std::vector<float>(4, 30.0f));
    const double above_tiny[3] = {0, 0, -10};
    const double flat_east[3] = {0, 1, 0};
    CHECK_FALSE(tiny.raySeabed(above_tiny, flat_east, 1e9));
    CHECK_FALSE(tiny.raySeabed(above_tiny, flat_east, inf));
    const double down[3] = {0, 0, -1};
    const auto bottom = tiny.raySeabed(above_tiny, down, inf);
    REQUIRE(bottom);
    CHECK(*bottom == doctest::Approx(20));
  }

  TEST_CASE("Chart::flat refuses a square outside the chart bounds") {
    CHECK(Chart::flat(50).rows() == 601);
    CHECK_THROWS_AS(Chart::flat(50, 3000, 1e-9), std::invalid_argument);
    CHECK_THROWS_AS(Chart::flat(50, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
    CHECK_THROWS_AS(Chart::flat(1e300), std::invalid_argument);
  }

  TEST_CASE("starfish sim --chart with a bad chart prints the error and exits 2") {
    const test::TempDir dir("chart-input");
    const std::string path = dir.file("bad.grid");
    std::ofstream(path) << "# cell_m 10 rows 2 cols 2\n# datum_lat nan\n1 1\n1 1\n";
    const auto r = test::runCommand(test::starfishBinary() + " sim " + test::sourcePath("missions/default.xml") +
                                    " --chart " + path + " 2>&1");
    CHECK(r.exit_code == 2);
    CHECK(r.output == path + ":2: datum_lat 'nan' is not a finite number\n");
  }
}
