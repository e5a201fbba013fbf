// The simulator's inputs (docs/robustness.md, "The simulator's inputs"): every number of
// `starfish sim` finite and in range before it becomes a time or a position, a start pose in open
// water, and an ODE error a FAILED simulator with the reason instead of an abort.
#include <doctest/doctest.h>

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "sim/simulator_component.hpp"
#include "test_support.hpp"
#include "tools/starfish/sim_arguments.hpp"

using namespace starfish;

namespace {

// The one line parseSimArguments writes for the arguments, which must be refused with exit 2.
std::string refusal(const std::vector<std::string>& arguments) {
  std::ostringstream out, err;
  const cli::ParsedSimArguments parsed = cli::parseSimArguments(arguments, out, err);
  CHECK_FALSE(parsed.arguments);
  CHECK(parsed.exit_code == 2);
  const std::string message = err.str();
  CHECK(std::count(message.begin(), message.end(), '\n') == 1);
  return message;
}

}  // namespace

TEST_SUITE("test_sim_inputs") {
  TEST_CASE("every number of starfish sim is finite and in range before it becomes a time or a position") {
    // The test binary has no data directory: the configuration is given, as a user may.
    const std::string mission = test::sourcePath("missions/default.xml"), config = test::sourcePath("vehicle/config/starfish.xml");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"--max-time", "nan"}, "starfish sim: --max-time: must be a number 1 to 1e+07, got nan"},
        {{"--warp", "nan"}, "starfish sim: --warp: must be a number 0.001 to 1e+06, got nan"},
        {{"--warp", "inf"}, "starfish sim: --warp: must be a number 0.001 to 1e+06, got inf"},
        {{"--start", "1e308,0,0,0"},
         "starfish sim: start '1e308,0,0,0': X and Y must be within 1e+06 m of the origin, Z at least -11000 m and HEADING -360..360 degrees"},
        {{"--start", "0,0,0,nan"}, "starfish sim: start '0,0,0,nan': 'nan' is not a finite number (expected X,Y,Z,HEADING)"},
        {{"--fault", "thruster@1e308"},
         "starfish sim: fault 'thruster@1e308': TIME must be 0 to 1e+07 seconds and DURATION more than 0 to 1e+07"},
        {{"--fault", "dropout:dvl@10+1e300"},
         "starfish sim: fault 'dropout:dvl@10+1e300': TIME must be 0 to 1e+07 seconds and DURATION more than 0 to 1e+07"},
        {{"--fault", "noisy:depth,1e300@10"}, "starfish sim: fault 'noisy:depth,1e300@10': FACTOR must be a positive number up to 1000"},
        {{"--fault", "battery_drain:1e9@10"},
         "starfish sim: fault 'battery_drain:1e9@10': battery_drain takes a positive FACTOR up to 1000, e.g. battery_drain:20@60"},
        {{"--obstacle", "0,0,1e300,5"},
         "starfish sim: obstacle '0,0,1e300,5': X and Y must be within 1e+06 m of the origin, RADIUS at most 10000 m and HEIGHT at most 11000 m"},
        {{"--obstacle", "0,inf,5,5"}, "starfish sim: obstacle '0,inf,5,5': 'inf' is not a finite number (expected X,Y,RADIUS,HEIGHT)"},
        {{"--current", "nan@90"}, "starfish sim: current 'nan@90': expected KNOTS@BEARING, e.g. 2@90"},
        {{"--command", "continue@1e308"}, "starfish sim: command 'continue@1e308': the time must be 0 to 10000000 seconds"},
        {{"--limit", "maximum_speed_m_s=inf"}, "starfish sim: limit 'maximum_speed_m_s=inf': maximum_speed_m_s must be a number from"},
        {{"--target", "nan,0"}, "starfish sim: target 'nan,0': 'nan' is not a finite number (expected X,Y)"},
        {{"--seed", "-1"}, "starfish sim: --seed: must be a whole number 0 to 9223372036854775807, got -1"},
        {{"--seed", "9223372036854775808"}, "starfish sim: --seed: must be a whole number 0 to 9223372036854775807, got 9223372036854775808"},
        {{"--command", "modify_path@5"}, "starfish sim: command 'modify_path@5': expected modify_path:INDEX:X,Y,DEPTH[;X,Y,DEPTH]...@SECONDS"},
    };
    for (const auto& [options, expected] : cases) {
      std::vector<std::string> arguments{mission, "--config", config};
      arguments.insert(arguments.end(), options.begin(), options.end());
      const std::string message = refusal(arguments);
      CAPTURE(message);
      CHECK(message.find(expected) != std::string::npos);
    }
    std::ostringstream out, err;
    const auto good = cli::parseSimArguments({mission, "--config", config, "--start", "10,20,-5,90", "--fault", "thruster@100", "--json"}, out, err);
    REQUIRE(good.arguments);
    CHECK(good.arguments->json);
    CHECK(good.arguments->run.start.heading_deg == 90);
    CHECK(good.arguments->run.faults.at(0).at == 100 * kMicrosPerSecond);
  }

  TEST_CASE("a start pose not in open water, or an obstacle over it, is an input error before ODE sees it") {
    const std::string sim = test::starfishBinary() + " sim " + test::sourcePath("missions/default.xml") + " --mission 1";
    const std::string terrain = " --chart " + test::sourcePath("missions/charts/terrain-15m.grid");
    const std::vector<std::pair<std::string, std::string>> cases{
        {terrain + " --start 0,0,-40,0",
         "--start: start 0,0,-40,0 is not in open water: z=-40 at x=0 y=0 is in the seabed (22.5 m of water there, the hull is 0.2 m across)"},
        {" --obstacle 0,0,5,60",
         "--obstacle: obstacle 0,0,5,60 overlaps the start 0,0,0,0: the hull at x=0 y=0 z=0 is inside it"},
        {" --chart " + test::sourcePath("missions/charts/coastal-2km.grid") + " --start 0,1800,0,0",
         "--start: start 0,1800,0,0 is not in open water: x=0 y=1800 is on land (the chart's 3 m above the water)"},
        {" --start 5000,0,0,0", "--start: start 5000,0,0,0 is not in open water: x=5000 y=0 is off the chart (x -3000..3000, y -3000..3000)"},
    };
    test::checkOneLineRefusals(sim, cases);
  }

  TEST_CASE("with --json an error is JSON on stdout too; a simulator configuration is refused with the plain one named") {
    const std::string sim = test::starfishBinary() + " sim " + test::sourcePath("missions/default.xml");
    for (const std::string& args : {std::string(" --max-time nan --json"), std::string(" --mission 9 --json")}) {
      CAPTURE(args);
      const auto r = test::runCommand("{ " + sim + args + " 2>/dev/null; }");
      CHECK(r.exit_code == 2);
      const auto json = nlohmann::json::parse(r.output, nullptr, false);
      REQUIRE(json.is_object());
      REQUIRE(json["errors"].size() == 1);
      CHECK(json["errors"][0].get<std::string>().find(args.find("nan") != std::string::npos ? "--max-time" : "no mission number 9") !=
            std::string::npos);
    }
    const auto r = test::runCommand(sim + " --config " + test::sourcePath("vehicle/config/starfish-sim.xml"));
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("starfish-sim.xml:") != std::string::npos);
    CHECK(r.output.find("runs a Simulator: this is a configuration for `starfish vehicle` or `launch` with the simulator; "
                        "starfish sim runs its own, so pass the plain vehicle configuration (vehicle/config/starfish.xml)") !=
          std::string::npos);
  }

  TEST_CASE("an ODE error or assertion throws PhysicsError instead of aborting the process") {
    sim::installOdeHandlers();
    CHECK_THROWS_WITH_AS(dDebug(2, "assertion \"%s\" failed", "bNormalizationResult"),
                         "ODE assertion 2: assertion \"bNormalizationResult\" failed", sim::PhysicsError);
    CHECK_THROWS_WITH_AS(dError(1, "bad %d", 7), "ODE error 1: bad 7", sim::PhysicsError);
    CHECK_NOTHROW(dMessage(3, "a warning ODE carries on after"));
  }

  TEST_CASE("a state that is not a state fails the Simulator with the reason; the process goes on") {
    InMemoryBus bus;
    Container container("sim", 50, bus, Channels());
    sim::SimSettings settings;
    settings.chart = Chart::flat(40, 500, 10);
    settings.start = {0, 0, -20, 0};
    settings.thruster_time_constant_s = NAN;  // forced: the settings reader never lets one through
    auto simulator = sim::makeSimulatorComponent("Simulator", container.context(), std::move(settings), 0, container.period());
    const C2Component& component = *simulator;
    container.add(std::move(simulator));
    test::Capture<sim_event_t> events(bus, "EVENTS");
    for (TimeUs t = 0; t <= 2'000'000 && !sim::simulatorFailureOf(component); t += 20'000) container.tick(t);
    REQUIRE(sim::simulatorFailureOf(component));
    CHECK(*sim::simulatorFailureOf(component) ==
          "physics engine error: the hull's state is not finite or its rotation not a unit quaternion");
    CHECK(component.state() == State::Error);
    CHECK(std::ranges::any_of(events.messages(), [](const sim_event_t& e) {
      return e.event == "physics engine error: the hull's state is not finite or its rotation not a unit quaternion";
    }));
    container.tick(2'020'000);  // stays failed, simulates nothing more
    CHECK(component.state() == State::Error);
  }

  TEST_CASE("the Simulator component's start setting in the seabed is a configuration error; built anyway, it fails at INIT") {
    const std::string text = "<vehicle>\n<container name=\"sim\" rate_hz=\"50\" drives_clock=\"true\">\n"
                             "<component type=\"Simulator\" seabed_depth=\"40\" start=\"0,0,-60,0\"/>\n</container></vehicle>";
    InMemoryBus bus;
    Diagnostics d;
    test::buildVehicle(text, bus, d);
    CHECK(test::linesOf(d) == std::vector<std::string>{"v.xml:3: Simulator: start 0,0,-60,0 is not in open water: z=-60 at x=0 y=0 "
                                                       "is in the seabed (40 m of water there, the hull is 0.2 m across)"});

    Container container("sim", 50, bus, Channels());
    sim::SimSettings settings;
    settings.chart = Chart::flat(40, 500, 10);
    settings.start = {0, 0, -60, 0};
    auto simulator = sim::makeSimulatorComponent("Simulator", container.context(), std::move(settings), 0, container.period());
    const C2Component& component = *simulator;
    container.add(std::move(simulator));
    container.tick(0);
    CHECK(component.state() == State::Error);
    REQUIRE(sim::simulatorFailureOf(component));
    CHECK(sim::simulatorFailureOf(component)->starts_with("start 0,0,-60,0 is not in open water: "));
  }

  TEST_CASE("SimWorld refuses a start inside the seabed instead of handing it to ODE") {
    sim::SimSettings settings;
    settings.chart = Chart::flat(40, 500, 10);
    settings.start = {0, 0, -45, 0};
    CHECK(sim::startPoseProblem(settings).starts_with("start 0,0,-45,0 is not in open water: z=-45 at x=0 y=0 is in the seabed"));
    CHECK_THROWS_AS(sim::SimWorld{settings}, std::invalid_argument);
  }

  TEST_CASE("a command that nothing in the vehicle acts on is refused before the run: EMERGENCY without a Safety_Officer") {
    test::TempDir dir;
    std::string config = test::fileText(test::sourcePath("vehicle/config/starfish.xml"));
    const auto officer = config.find("    <component type=\"Safety_Officer\"");
    REQUIRE(officer != std::string::npos);
    config.erase(officer, config.find('\n', officer) + 1 - officer);
    // Its charts are named relative to the shipped file's folder: here they are named whole.
    for (auto at = config.find("../../"); at != std::string::npos; at = config.find("../../", at))
      config.replace(at, 6, test::sourcePath(""));
    const std::string path = dir.file("no-safety-officer.xml");
    { std::ofstream(path) << config; }
    const auto run = test::runCommand("cd " + test::sourcePath("") + " && " + test::starfishBinary() +
                                      " sim missions/default.xml --config " + path + " --command emergency@30");
    CHECK(run.exit_code == 2);
    CHECK(run.output == "--command: command EMERGENCY at 30 s: no Safety_Officer in the vehicle configuration to act on it\n");
  }

  TEST_CASE("a leg beyond the vehicle's limits or off the chart it knows is refused before the run, as mission check does") {
    const std::string sim = "cd " + test::sourcePath("") + " && " + test::starfishBinary() + " sim missions/bench-short.xml";
    const auto deep = test::runCommand(sim + " --limit maximum_depth_m=3");
    CHECK(deep.exit_code == 2);
    CHECK(deep.output == "missions/bench-short.xml:9: mission 1 leg 0: depth 5 m is deeper than the vehicle's maximum depth 3 m\n");
    const auto off = test::runCommand("cd " + test::sourcePath("") + " && " + test::starfishBinary() +
                                      " sim missions/default.xml --chart missions/charts/flat-50m.grid");
    CHECK(off.exit_code == 2);
    CHECK(off.output.find("missions/default.xml:12: mission 1 leg 2: x=-52 y=1350 is off the chart missions/charts/flat-50m.grid "
                          "(x -1000..1000, y -1000..1000)\n") != std::string::npos);
  }
}
