// Each component's wiring on an in-memory bus: its inputs reach its law, its outputs leave on the
// declared channels, and RESET clears what the component says it clears.
#include <doctest/doctest.h>

#include <algorithm>

#include "common/component_registry.hpp"
#include "sim/simulator_component.hpp"
#include "test_support.hpp"
#include "vehicle/components.hpp"

using namespace starfish;

namespace {

// One component of a type in a container of its own, fed and read through the bus.
struct Rig {
  InMemoryBus bus;
  std::vector<std::unique_ptr<Container>> containers;
  TimeUs now = 0;

  Rig(const std::string& type, const std::string& attributes = "", const std::string& script = "") {
    const std::string text = "<vehicle" + (script.empty() ? "" : " mission_script=\"" + script + "\"") +
                             "><container name=\"c\" rate_hz=\"10\"><component type=\"" + type + "\" " + attributes +
                             "/></container></vehicle>";
    Diagnostics d;
    containers = test::buildVehicle(text, bus, d);
    REQUIRE_FALSE(d.hasErrors());
    REQUIRE(containers.size() == 1);
  }
  C2Component& component() { return *containers[0]->components()[0]; }
  void step(int ticks = 1) {
    for (int i = 0; i < ticks; ++i) {
      containers[0]->tick(now);
      now += 100'000;
    }
  }
  void command(Event event, int argument = 0) {
    component_command_t c{};
    c.utime = now;
    c.target = component().name();
    c.source = "test";
    c.event = static_cast<std::int8_t>(event);
    c.argument = argument;
    Channels names;
    bus.send(names.of(channel::kCommand, c.target), c);
    step();
  }
  // FAIL then RESET: back through INIT to STANDBY with the component's own data cleared.
  void reset() {
    command(Event::Fail);
    CHECK(component().state() == State::Error);
    command(Event::Reset);
    step(2);
    CHECK(component().state() == State::Standby);
  }
};

nav_state_t navAt(double x, double y) {
  nav_state_t n{};
  n.position_m[0] = x;
  n.position_m[1] = y;
  n.velocity_valid = true;
  return n;
}

}  // namespace

TEST_SUITE("test_wiring") {
  TEST_CASE("Navigator: a GPS fix becomes NAV_STATE; RESET forgets it and goes back to the launch position") {
    Rig rig("Navigator", "initial_x=\"5\" initial_y=\"6\"");
    test::Capture<nav_state_t> nav(rig.bus, "NAV_STATE");
    rig.step(2);
    gps_fix_t fix{};
    fix.fix = true;
    fix.x_m = 100;
    fix.y_m = 200;
    rig.bus.send("GPS", fix);
    rig.step(2);
    REQUIRE_FALSE(nav.messages().empty());
    CHECK(nav.messages().back().position_m[0] > 20);  // pulled from the launch point towards the fix
    rig.reset();
    rig.step();
    CHECK(nav.messages().back().position_m[0] == doctest::Approx(5));
    CHECK(nav.messages().back().position_m[1] == doctest::Approx(6));
  }

  TEST_CASE("Path_Executor: START with a path commands the actuators; an ABORT message moves it to ABORT; "
            "RESET forgets the path") {
    Rig rig("Path_Executor");
    test::Capture<thruster_cmd_t> thrust(rig.bus, "THRUSTER_CMD");
    test::Capture<leg_progress_t> progress(rig.bus, "LEG_PROGRESS");
    rig.step(2);
    mission_tasks_t tasks{};
    mission_task_t steer{};
    steer.type = mission_task_t::STEER;
    steer.x_m = 200;
    steer.cruising_speed_m_s = 1.5;
    steer.waypoint_radius_m = 10;
    tasks.tasks = {steer};
    tasks.task_count = 1;
    tasks.timeout_s = 600;
    mission_path_t path{};
    path.count = 1;
    path.x_m = {200};
    path.y_m = {0};
    path.z_m = {-2};
    path.leg = {0};
    path.leg_end = {true};
    path.revision = 1;
    rig.bus.send("MISSION_TASKS", tasks);
    rig.bus.send("MISSION_PATH", path);
    rig.bus.send("NAV_STATE", navAt(0, 0));
    rig.step();
    rig.command(Event::Start, 1);
    rig.step(3);
    CHECK(rig.component().state() == State::Run);
    REQUIRE_FALSE(thrust.messages().empty());
    CHECK(thrust.messages().back().percent > 0);
    CHECK(thrust.messages().back().source == "Path_Executor");
    CHECK_FALSE(progress.messages().empty());

    mission_command_t abort{};
    abort.command = mission_command_t::ABORT;
    abort.abort_mode = mission_state_t::ABORT_IMMEDIATE;
    abort.reason = "test abort";
    abort.utime = 0;  // a latched repeat of an order from before this mission started: ignored
    rig.bus.send("MISSION_COMMAND", abort);
    rig.step();
    CHECK(rig.component().state() == State::Run);
    test::Capture<sim_event_t> events(rig.bus, "EVENTS");
    abort.utime = rig.now;
    rig.bus.send("MISSION_COMMAND", abort);
    rig.step();
    // At the surface already, the immediate abort ends in the same tick: ABORT, then STANDBY.
    CHECK(rig.component().state() == State::Standby);
    bool aborted = false;
    for (const auto& e : events.messages()) aborted |= e.event == "abort manoeuvre finished";
    CHECK(aborted);

    rig.command(Event::Stop);
    rig.command(Event::Restart);
    rig.step(2);
    rig.reset();
    rig.command(Event::Start, 1);  // the path was forgotten: START fails
    CHECK(rig.component().state() == State::Error);
  }

  TEST_CASE("Task_Planner: START plans from NAV_STATE and latches tasks, path and status; "
            "RESET forgets the position") {
    Rig rig("Task_Planner", "", test::sourcePath("missions/default.xml"));
    test::Capture<plan_status_t> status(rig.bus, "PLAN_STATUS");
    test::Capture<mission_path_t> path(rig.bus, "MISSION_PATH");
    rig.step(2);
    rig.bus.send("NAV_STATE", navAt(0, 0));
    rig.step();
    rig.command(Event::Start, 1);
    rig.step(2);
    REQUIRE(status.messages().size() == 1);
    CHECK(status.messages()[0].ok);
    CHECK(status.messages()[0].mission == 1);
    REQUIRE(path.messages().size() == 1);
    CHECK(path.messages()[0].count > 0);
    rig.step(12);  // latched: re-sent every second
    CHECK(status.messages().size() >= 2);
    CHECK(status.messages().back().path_revision == status.messages().front().path_revision);

    rig.command(Event::Complete);
    rig.reset();
    rig.command(Event::Start, 1);
    rig.step(2);
    CHECK_FALSE(status.messages().back().ok);
    CHECK(status.messages().back().reason == "no vehicle position yet");
  }

  TEST_CASE("Captain: operator START orders the Task_Planner once every component is ready; RESET forgets the "
            "mission") {
    const std::string text =
        "<vehicle><container name=\"c\" rate_hz=\"10\"><component type=\"Captain\"/></container>"
        "<container name=\"m\" rate_hz=\"10\"><component type=\"Task_Planner\"/></container>"
        "<container name=\"s\" rate_hz=\"10\"><component type=\"Safety_Officer\"/></container></vehicle>";
    Diagnostics d;
    InMemoryBus bus;
    auto containers = test::buildVehicle(text, bus, d);
    REQUIRE(containers.size() == 3);
    Container& captain = *containers[0];  // only the Captain ticks: the Task_Planner is played by hand
    test::Capture<component_command_t> orders(bus, "C2_COMMAND_TASK_PLANNER");
    test::Capture<mission_state_t> state(bus, "MISSION_STATE");
    component_status_t ready{};
    ready.name = "Task_Planner";
    ready.state = static_cast<std::int8_t>(State::Standby);
    bus.send("C2_STATUS_TASK_PLANNER", ready);
    ready.name = "Safety_Officer";  // not ticked either: present, as the Captain asks (rule 1b)
    bus.send("C2_STATUS_SAFETY_OFFICER", ready);
    operator_command_t start{};
    start.command = operator_command_t::START;
    start.mission = 3;
    start.message_id = 1;
    bus.send("OPERATOR_COMMAND", start);
    TimeUs t = 0;
    for (; t < 500'000; t += 100'000) captain.tick(t);
    REQUIRE_FALSE(orders.messages().empty());
    CHECK(orders.messages()[0].event == static_cast<std::int8_t>(Event::Start));
    CHECK(orders.messages()[0].argument == 3);
    CHECK(state.messages().back().mode == +mission_state_t::RUNNING);
    CHECK(state.messages().back().mission == 3);

    auto& component = *captain.components()[0];
    component_command_t fail{};
    fail.target = "Captain";
    fail.event = static_cast<std::int8_t>(Event::Fail);
    fail.utime = t;
    bus.send("C2_COMMAND_CAPTAIN", fail);
    component_command_t reset = fail;
    reset.event = static_cast<std::int8_t>(Event::Reset);
    bus.send("C2_COMMAND_CAPTAIN", reset);
    for (const TimeUs end = t + 300'000; t < end; t += 100'000) captain.tick(t);
    CHECK(component.state() == State::Standby);
    for (const TimeUs end = t + 1'100'000; t < end; t += 100'000) captain.tick(t);
    CHECK(state.messages().back().mode == +mission_state_t::IDLE);
    CHECK(state.messages().back().mission == 0);
  }

  TEST_CASE("Health_Monitor: a leak becomes an EMERGENCY record on HEALTH; RESET forgets it") {
    Rig rig("Health_Monitor", "publish_period_s=\"0.1\"");
    test::Capture<health_report_t> health(rig.bus, "HEALTH");
    leak_t leak{};
    leak.utime = 0;
    leak.section = "nose";
    leak.leak = true;
    leak.valid = true;
    rig.bus.send("LEAK", leak);
    rig.step(2);
    auto leakRecord = [&]() -> const health_record_t* {
      for (const auto& r : health.messages().back().records)
        if (r.device == "leak.nose") return &r;
      return nullptr;
    };
    REQUIRE(leakRecord() != nullptr);
    CHECK(leakRecord()->severity == +health_record_t::EMERGENCY);
    rig.reset();
    rig.step();
    CHECK(leakRecord() == nullptr);
  }

  TEST_CASE("Obstacle_Detector: a return over three scans becomes a report on OBSTACLES and an event; an "
            "invalid scan is blindness, on EVENTS too; RESET leaves it blind") {
    Rig rig("Obstacle_Detector", "persistence_scans=\"3\"");
    test::Capture<obstacle_report_t> reports(rig.bus, "OBSTACLES");
    test::Capture<sim_event_t> events(rig.bus, "EVENTS");
    rig.step(2);
    REQUIRE_FALSE(reports.messages().empty());
    CHECK(reports.messages().back().blind);
    for (int i = 0; i < 3; ++i) {
      nav_state_t nav = navAt(0, 0);
      nav.utime = rig.now;
      nav.depth_m = 20;
      nav.position_m[2] = -20;
      nav.altitude_m = 20;
      rig.bus.send("NAV_STATE", nav);
      sonar_scan_t scan{};
      scan.utime = rig.now;
      scan.valid = true;
      scan.beam_count = 1;
      scan.beam_angle_rad = {0};
      scan.range_m = {25};
      scan.max_range_m = 60;
      scan.beam_width_rad = 0.05f;
      scan.beam_height_rad = 0.61f;
      rig.bus.send("FLS", scan);
      rig.step(2);
    }
    const obstacle_report_t& report = reports.messages().back();
    CHECK_FALSE(report.blind);
    REQUIRE(report.count == 1);
    CHECK(report.x_m[0] == doctest::Approx(25.8));  // 25 m ahead of the sonar, 0.8 m ahead of the centre
    const auto announced = [&] {
      return std::ranges::count_if(events.messages(), [](const sim_event_t& e) { return e.event.starts_with("obstacle at"); });
    };
    CHECK(announced() == 1);
    sonar_scan_t dead{};
    dead.utime = rig.now;
    rig.bus.send("FLS", dead);  // not valid
    rig.step();
    CHECK(reports.messages().back().blind);
    CHECK(events.messages().back().event == "obstacle detection blind: sonar invalid");
    rig.reset();
    rig.step();
    CHECK(reports.messages().back().blind);
    CHECK(reports.messages().back().count == 0);
  }

  TEST_CASE("Simulator: thrust moves the hull and its sensors publish; the clock and truth go out") {
    Rig rig("Simulator", "seabed_depth=\"40\"");
    test::Capture<depth_t> depth(rig.bus, "DEPTH");
    test::Capture<sim_clock_t> clock(rig.bus, "SIM_CLOCK");
    test::Capture<ground_truth_t> truth(rig.bus, "SIM_TRUTH");
    thruster_cmd_t thrust{};
    thrust.percent = 80;
    thrust.source = "test";
    for (int i = 0; i < 100; ++i) {
      rig.bus.send("THRUSTER_CMD", thrust);
      rig.step();
    }
    CHECK_FALSE(depth.messages().empty());
    REQUIRE_FALSE(clock.messages().empty());
    CHECK(clock.messages().back().utime == rig.now - 100'000);
    REQUIRE_FALSE(truth.messages().empty());
    CHECK(truth.messages().back().position_m[0] > 2);  // 10 s at 80 % from rest: it moved north
  }
}
