#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "common/chart.hpp"
#include "common/geodesy.hpp"
#include "test_support.hpp"

using namespace starfish;

TEST_SUITE("test_chart") {
  TEST_CASE("a small chart: header, bilinear depth, no-data, forbidden zone") {
    const std::string text =
        "# source test\n# datum_lat 1.5 datum_lon 103.5\n# cell_m 10 rows 3 cols 3\n"
        "# origin_x_m -10 origin_y_m -10\n# forbidden harbour 0,0 5,0 5,5 0,5\n"
        "10 10 10\n10 20 nan\n10 10 10\n";
    Diagnostics d;
    auto chart = Chart::parse(text, "c.grid", d);
    REQUIRE(chart);
    CHECK(chart->rows() == 3);
    CHECK(chart->datumLatitude() == 1.5);
    CHECK(chart->depthAt(-10, -10) == doctest::Approx(10));
    CHECK(chart->depthAt(0, 0) == doctest::Approx(20));
    CHECK(chart->depthAt(-5, -5) == doctest::Approx(12.5));
    CHECK(std::isnan(chart->depthAt(5, 5)));     // next to the nan cell
    CHECK(std::isnan(chart->depthAt(50, 0)));    // outside
    CHECK(chart->inForbiddenZone(2, 2));
    CHECK_FALSE(chart->inForbiddenZone(-2, 2));
  }

  TEST_CASE("ray marching finds the seabed without skipping a steep step") {
    std::vector<float> depths(100 * 100, 50.0f);
    for (int r = 50; r < 52; ++r)
      for (int c = 0; c < 100; ++c) depths[static_cast<std::size_t>(r) * 100 + c] = 5.0f;  // a 2-cell wall
    Chart chart(100, 100, 1.0, 0, 0, depths);
    const double origin[3] = {10, 50, -10};
    const double north[3] = {1, 0, 0};
    auto hit = chart.raySeabed(origin, north, 100);
    REQUIRE(hit);
    CHECK(*hit == doctest::Approx(39.5).epsilon(0.02));  // the wall's slope starts at x = 49
    const double down[3] = {0, 0, -1};
    auto bottom = chart.raySeabed(origin, down, 100);
    REQUIRE(bottom);
    CHECK(*bottom == doctest::Approx(40).epsilon(0.001));
    const double up[3] = {0, 0, 1};
    CHECK_FALSE(chart.raySeabed(origin, up, 100));
  }

  TEST_CASE("the shipped NAVO JD211 chart loads with its datum and no-data cells") {
    Diagnostics d;
    auto chart = Chart::load(test::sourcePath("missions/charts/navo_jd211_bering_4m.grid"), d);
    REQUIRE(chart);
    CHECK(chart->rows() == 558);
    CHECK(chart->cols() == 777);
    CHECK(chart->cell() == 4);
    CHECK(chart->datumLatitude() == doctest::Approx(65.29655178));
    CHECK(chart->datumLongitude() == doctest::Approx(-168.41948285));
    CHECK(std::isnan(chart->depthAt(0, 0)));
    const double mid = chart->depthAt(288 * 4, 370 * 4);  // inside the largest no-nan rectangle
    CHECK(mid > 51);
    CHECK(mid < 53);
  }

  TEST_CASE("local metres and latitude/longitude convert both ways on the datum's tangent plane") {
    LocalFrame frame(1.3171, 103.7482);  // Pandan Reservoir, the default datum
    double lat = 0, lon = 0;
    frame.toGeodetic(1000, 0, lat, lon);  // 1 km north
    CHECK(lat - 1.3171 == doctest::Approx(1000 / 110574.0).epsilon(0.002));
    CHECK(lon == doctest::Approx(103.7482).epsilon(1e-9));
    frame.toGeodetic(0, 1000, lat, lon);  // 1 km east
    CHECK(lon - 103.7482 == doctest::Approx(1000 / (111320.0 * std::cos(1.3171 * std::numbers::pi / 180))).epsilon(0.003));
    double x = 0, y = 0;
    frame.toGeodetic(-399, 947, lat, lon);
    frame.toLocal(lat, lon, x, y);
    CHECK(x == doctest::Approx(-399).epsilon(1e-6));
    CHECK(y == doctest::Approx(947).epsilon(1e-6));
  }

  TEST_CASE("a chart file is parsed once, and again when it changes") {
    const test::TempDir dir("chart-reload");
    const auto path = dir.path() / "reload.grid";
    auto write = [&](const std::string& text) {
      std::ofstream(path) << text;
    };
    write("# cell_m 10 rows 2 cols 2\n10 10\n10 10\n");
    Diagnostics d;
    const auto first = Chart::load(path.string(), d);
    const auto again = Chart::load(path.string(), d);
    REQUIRE(first);
    REQUIRE(again);
    CHECK(again->depthAt(5, 5) == doctest::Approx(10));
    write("# cell_m 10 rows 2 cols 2\n20.5 20.5\n20.5 20.5\n");
    const auto changed = Chart::load(path.string(), d);
    REQUIRE(changed);
    CHECK(changed->depthAt(5, 5) == doctest::Approx(20.5));
  }

  TEST_CASE("every shipped chart loads") {
    for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath("missions/charts"))) {
      if (entry.path().extension() != ".grid") continue;
      CAPTURE(entry.path().string());
      Diagnostics d;
      CHECK(Chart::load(entry.path().string(), d).has_value());
    }
  }
}
