// `starfish batch`'s parts (docs/batch.md): distributions, the spec, case generation,
// classification and statistics. The command itself, flying cases, is test_batch_runs.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "test_support.hpp"
#include "tools/batch/batch_case.hpp"
#include "tools/batch/batch_directory.hpp"
#include "tools/batch/batch_spec.hpp"
#include "tools/batch/batch_statistics.hpp"
#include "tools/batch/case_outcome.hpp"
#include "tools/batch/distribution.hpp"

using namespace starfish;
using namespace starfish::batch;

namespace {

std::string shortSpec() { return test::sourcePath("tests/data/batch/short.xml"); }
}  // namespace

TEST_SUITE("test_batch") {
  TEST_CASE("distributions: each form, its range, and a refusal naming what was expected") {
    std::string error;
    const auto fixed = Distribution::parse("2.5", error);
    REQUIRE(fixed);
    CHECK_FALSE(fixed->varies());
    CHECK(std::get<double>(fixed->sample(1, 2)) == 2.5);
    const auto uniform = Distribution::parse("uniform(1, 3)", error);
    REQUIRE(uniform);
    CHECK(uniform->minimum() == 1);
    CHECK(uniform->maximum() == 3);
    const auto whole = Distribution::parse("int(0,2)", error);
    REQUIRE(whole);
    std::set<double> seen;
    Stream stream(1, 0, "n");
    for (int i = 0; i < 200; ++i) {
      const double u = std::get<double>(uniform->sample(stream.next(), stream.next()));
      CHECK(u >= 1);
      CHECK(u < 3);
      seen.insert(std::get<double>(whole->sample(stream.next(), 0)));
    }
    CHECK(seen == std::set<double>{0, 1, 2});
    const auto words = Distribution::parse("choice(depth,altitude)", error);
    REQUIRE(words);
    CHECK_FALSE(words->numeric());
    CHECK(words->values().size() == 2);
    const auto normal = Distribution::parse("normal(0,2)", error);
    REQUIRE(normal);
    CHECK(normal->maximum() == 12);
    CHECK_FALSE(Distribution::parse("uniform(3,1)", error));
    CHECK(error == "uniform(3,1): B must not be below A");
    CHECK_FALSE(Distribution::parse("gamma(1,2)", error));
    CHECK(error == "unknown distribution 'gamma' (uniform, normal, int or choice)");
    CHECK_FALSE(Distribution::parse("uniform(1,nan)", error));
    CHECK(error == "expected uniform(A,B) with two finite numbers, got uniform(1,nan)");
    CHECK_FALSE(Distribution::parse("int(0.5,2)", error));
    CHECK(error == "int(0.5,2): A and B must be whole numbers at most 10^9 apart");
  }

  TEST_CASE("a parameter's stream is its own: the same case and name give the same draws, another name others") {
    Stream a(1, 5, "current.speed_kn"), again(1, 5, "current.speed_kn"), other(1, 5, "current.bearing_deg"), next(1, 6, "current.speed_kn");
    const std::uint64_t first = a.next();
    CHECK(first == again.next());
    CHECK(first != other.next());
    CHECK(first != next.next());
    CHECK(caseSeed(1, 5) == caseSeed(1, 5));
    CHECK(caseSeed(1, 5) != caseSeed(1, 6));
    CHECK(caseSeed(1, 5) < (std::uint64_t{1} << 63));
  }

  TEST_CASE("Wilson intervals and McNemar's exact test against worked values") {
    auto [low, high] = wilsonInterval(5, 10);
    CHECK(low == doctest::Approx(0.2366).epsilon(1e-3));
    CHECK(high == doctest::Approx(0.7634).epsilon(1e-3));
    std::tie(low, high) = wilsonInterval(10, 10);
    CHECK(low == doctest::Approx(0.7225).epsilon(1e-3));
    CHECK(high == doctest::Approx(1.0));
    std::tie(low, high) = wilsonInterval(0, 10);
    CHECK(low == doctest::Approx(0.0));
    CHECK(high == doctest::Approx(0.2775).epsilon(1e-3));
    CHECK(mcnemarExactP(0, 0) == 1.0);
    CHECK(mcnemarExactP(10, 0) == doctest::Approx(2.0 / 1024));
    CHECK(mcnemarExactP(3, 1) == doctest::Approx(0.625));
    CHECK(mcnemarExactP(1, 3) == doctest::Approx(0.625));
    CHECK(quantile({3, 1, 2}, 0.5) == 2);
    CHECK(quantile({0, 10}, 0.95) == doctest::Approx(9.5));
  }

  TEST_CASE("a case's class, row by row: touching anything comes before the outcome") {
    const auto summary = [](const char* outcome, int collisions, int seabed) {
      return nlohmann::json{{"outcome", outcome}, {"collisions", collisions}, {"seabed_contacts", seabed}};
    };
    const ProcessEnd exited0{false, 0, 0}, exited1{false, 1, 0};
    CHECK(classify(exited0, summary("COMPLETED", 0, 0)) == CaseClass::Success);
    CHECK(classify(exited0, summary("COMPLETED", 1, 0)) == CaseClass::Collision);
    CHECK(classify(exited0, summary("COMPLETED", 0, 2)) == CaseClass::SeabedContact);
    CHECK(classify(exited1, summary("ABORTED", 1, 1)) == CaseClass::Collision);
    CHECK(classify(exited1, summary("ABORTED", 0, 0)) == CaseClass::Aborted);
    CHECK(classify(exited1, summary("EMERGENCY", 0, 0)) == CaseClass::Emergency);
    CHECK(classify(exited1, summary("TIMEOUT", 0, 0)) == CaseClass::Timeout);
    CHECK(classify(exited1, summary("FAILED", 0, 0)) == CaseClass::Failed);
    CHECK(classify({true, -1, 9}, nullptr) == CaseClass::Hang);
    CHECK(classify({false, -1, 11}, nullptr) == CaseClass::Crash);
    CHECK(classify({false, 2, 0}, nullptr) == CaseClass::Invalid);
    CHECK(classify(exited1, nullptr) == CaseClass::Crash);  // no summary to read
    for (const CaseClass c : {CaseClass::Success, CaseClass::Hang, CaseClass::SeabedContact, CaseClass::Timeout})
      CHECK(parseCaseClass(nameOf(c)) == c);
  }

  TEST_CASE("a spec's problems at FILE:LINE, word for word") {
    const test::TempDir dir("batch-spec");
    const auto refused = [&](const std::string& body) {
      const std::string file = dir.file("spec.xml");
      std::ofstream(file) << "<batch runs=\"3\">\n" << body << "\n</batch>\n";
      Diagnostics d;
      CHECK_FALSE(loadBatchSpec(file, d));
      const auto lines = test::linesOf(d);
      return lines.empty() ? std::string() : lines.front().substr(file.size() + 1);
    };
    const std::string mission = "<mission file=\"" + test::sourcePath("missions/bench-short.xml") + "\"/>";
    CHECK(refused(mission + "<current speed_kn=\"uniform(0,20)\"/>") ==
          "2: <current>: attribute 'speed_kn' = 'uniform(0,20)' reaches beyond 0 .. 10");
    CHECK(refused(mission + "<avoidance mode=\"choice(depth,sideways)\"/>") ==
          "2: <avoidance>: attribute 'mode' takes one of depth, altitude, got 'choice(depth,sideways)'");
    CHECK(refused(mission + "<obstacles kind=\"pyramid\" height_m=\"3\"/>") ==
          "2: <obstacles>: attribute 'kind' is cylinder, wall or ring, got 'pyramid'");
    CHECK(refused(mission + "<fault kind=\"stuck:attitude\" at_s=\"10\"/>").find("2: <fault>: attribute 'kind': 'stuck:attitude' is no fault") == 0);
    CHECK(refused(mission + "<fault kind=\"choice(thruster,3)\" at_s=\"10\"/>") ==
          "2: <fault>: attribute 'kind' takes fault kinds, not numbers: 'choice(thruster,3)'");
    CHECK(refused(mission + "<obstacles kind=\"cylinder\" radius_m=\"1\" height_m=\"3\" pillars=\"4\"/>") ==
          "2: <obstacles>: unknown attribute 'pillars'");
    CHECK(refused(mission + "<limit name=\"maximum_speed\" value=\"1\"/>").find("2: <limit>: attribute 'name': no vehicle limit 'maximum_speed' (one of ") == 0);
    CHECK(refused(mission + "<currents speed_kn=\"1\"/>") == "2: unknown element <currents> (see docs/batch.md)");
    CHECK(refused(mission + "<current speed=\"1\"/>") == "2: <current>: unknown attribute 'speed'");
    CHECK(refused("<mission file=\"nowhere.xml\"/>") == "2: <mission>: attribute 'file': no such file " + dir.file("nowhere.xml"));
    CHECK(refused("<chart seabed_depth=\"50\"/>") == "1: <batch> needs a <mission file=...>");
  }

  TEST_CASE("a case depends on nothing but the spec and its index; obstacles keep clear of the start and the waypoints") {
    Diagnostics d;
    auto spec = loadBatchSpec(shortSpec(), d);
    REQUIRE(spec);
    for (int i = 0; i < 6; ++i) {
      const BatchCase c = makeCase(*spec, i), again = makeCase(*spec, i);
      CHECK(c.sim_arguments == again.sim_arguments);
      CHECK(c.parameters == again.parameters);
      CHECK(c.id == caseId(i));
      const double speed = c.parameters["current.speed_kn"];
      CHECK(speed >= 0);
      CHECK(speed <= 1);
    }
    CHECK(makeCase(*spec, 0).sim_arguments != makeCase(*spec, 1).sim_arguments);
    // Every cylinder of a thousand cases at least clear_of_start_m (30) plus its radius from the start.
    std::string error;
    spec->obstacles.front().count = *Distribution::parse("int(3,3)", error);
    spec->obstacles.front().offset_m = *Distribution::parse("uniform(-5,5)", error);
    int placed = 0;
    for (int i = 0; i < 200; ++i) {
      const BatchCase c = makeCase(*spec, i);
      for (std::size_t a = 0; a + 1 < c.sim_arguments.size(); ++a) {
        if (c.sim_arguments[a] != "--obstacle") continue;
        double x = 0, y = 0, r = 0, h = 0;
        REQUIRE(std::sscanf(c.sim_arguments[a + 1].c_str(), "%lf,%lf,%lf,%lf", &x, &y, &r, &h) == 4);
        CHECK(std::hypot(x, y) >= 30 + r);
        CHECK(std::hypot(x - -50, y - 120) >= 15 + r);  // WaypointRadius 10 + 5
        ++placed;
      }
    }
    CHECK(placed > 100);
  }

  TEST_CASE("a bearing that rounds to 360 is written as 0, which starfish sim takes") {
    Diagnostics d;
    auto spec = loadBatchSpec(shortSpec(), d);
    REQUIRE(spec);
    std::string error;
    spec->current_bearing_deg = *Distribution::parse("359.96", error);
    spec->start_heading_deg = *Distribution::parse("-0.01", error);
    const BatchCase c = makeCase(*spec, 0);
    const auto after = [&](const std::string& option) {
      const auto at = std::find(c.sim_arguments.begin(), c.sim_arguments.end(), option);
      return at == c.sim_arguments.end() ? std::string() : *(at + 1);
    };
    CHECK(after("--current").ends_with("@0"));
    CHECK(after("--start").ends_with(",0"));
  }

}
