#include <doctest/doctest.h>

#include "common/component_registry.hpp"
#include "common/container.hpp"
#include "common/numbers.hpp"
#include "test_support.hpp"
#include "vehicle/components.hpp"

using namespace starfish;

namespace {

// A component that records when its handler ran and what it saw, and latches PLAN_STATUS.
class Probe final : public C2Component {
 public:
  Probe(const std::string& name, ComponentContext& context, int& builds) : C2Component(name, context) {
    ++builds;
    subscribe(channel::kDepth, [this](const depth_t& m) {
      handled_at.push_back(now());
      depths.push_back(m.depth_m);
    });
    subscribe(channel::kPlanStatus, [this](const plan_status_t&) { ++plans_seen; });
  }
  void latch(int mission) {
    plan_status_t p{};
    p.mission = static_cast<std::int16_t>(mission);
    plan_out_.send(p);
  }
  std::vector<TimeUs> handled_at;
  std::vector<double> depths;
  int plans_seen = 0;
  int cleared = 0;

 protected:
  void clear() override {
    ++cleared;
    depths.clear();
  }

 private:
  Output<plan_status_t> plan_out_ = publishes(channel::kPlanStatus);
};

component_command_t order(const std::string& target, Event event, TimeUs at) {
  component_command_t c{};
  c.utime = at;
  c.target = target;
  c.source = "test";
  c.event = static_cast<std::int8_t>(event);
  return c;
}

ComponentSettings settingsOf(std::map<std::string, std::string> values) {
  return ComponentSettings("v.xml", 7, std::move(values));
}

std::vector<std::string> reported(const ComponentSettings& s) {
  Diagnostics d;
  s.report("Probe", d);
  return test::linesOf(d);
}

}  // namespace

TEST_SUITE("test_framework") {
  TEST_CASE("the one number parser takes whole finite numbers only") {
    CHECK(parseReal(" 2.5 ") == 2.5);
    CHECK(parseReal("+1e3") == 1000.0);
    CHECK_FALSE(parseReal("2.5x"));
    CHECK_FALSE(parseReal(""));
    bool not_finite = false;
    CHECK_FALSE(parseReal("1e999", &not_finite));
    CHECK(not_finite);
    CHECK_FALSE(parseReal("nan", &not_finite));
    CHECK(not_finite);
    CHECK_FALSE(parseReal("ten", &not_finite));
    CHECK_FALSE(not_finite);
    CHECK(parseInteger("42") == 42);
    CHECK_FALSE(parseInteger("2.5"));
    CHECK_FALSE(parseInteger("1e3"));
    CHECK_FALSE(parseInteger("99999999999999999999"));
    CHECK(formatNumber(0.5) == "0.5");
    CHECK(formatNumber(20) == "20");
    CHECK(wrapAngle(3 * 3.14159265358979) == doctest::Approx(3.14159265358979));
  }

  TEST_CASE("declared parameters: defaults, ranges and kinds, with FILE:LINE diagnostics") {
    const auto s = settingsOf({{"gain", "7"}, {"count", "2.5"}, {"mode", "fast"}, {"limit", "nan"}, {"far", "1e6"}});
    CHECK(s.real({"gain", "m", 1, 0, 10, "a gain"}) == 7);
    CHECK(s.real({"unset", "m", 3, 0, 10, "not given"}) == 3);
    CHECK(s.integer({"count", "", 4, 1, 9, "an integer"}) == 4);
    CHECK(s.choice({"mode", {"slow", "steady"}, "a choice"}) == "slow");
    CHECK(s.real({"limit", "s", 1, 0, 5, "finite"}) == 1);
    CHECK(s.real({"far", "m", 1, 0, 1000, "bounded"}) == 1);
    const auto lines = reported(s);
    REQUIRE(lines.size() == 4);
    CHECK(lines[0] == "v.xml:7: Probe: count='2.5' is not an integer");
    CHECK(lines[1] == "v.xml:7: Probe: mode='fast' is not one of slow, steady");
    CHECK(lines[2] == "v.xml:7: Probe: limit='nan' is not a finite number");
    CHECK(lines[3] == "v.xml:7: Probe: far=1e6 is out of range [0, 1000] m");
    REQUIRE(s.declared().size() == 6);
    CHECK(s.declared()[0].name == "gain");
    CHECK(s.declared()[0].unit == "m");
    CHECK(s.declared()[0].default_text == "1");
    CHECK(s.declared()[1].kind == ParameterSpec::Kind::Real);
    CHECK(s.declared()[2].kind == ParameterSpec::Kind::Integer);
    CHECK(s.declared()[3].choices == std::vector<std::string>{"slow", "steady"});
  }

  TEST_CASE("a path parameter is taken from the configuration's folder") {
    const auto s = settingsOf({{"chart", "../charts/a.grid"}, {"abs", "/data/b.grid"}});
    ComponentSettings in_folder("/etc/starfish/vehicle.xml", 1, {{"chart", "charts/a.grid"}});
    CHECK(in_folder.path({"chart", "", "a chart"}) == "/etc/starfish/charts/a.grid");
    CHECK(s.path({"abs", "", "absolute"}) == "/data/b.grid");
    CHECK(s.path({"none", "", "unset"}).empty());
  }

  TEST_CASE("an out-of-range parameter in a vehicle configuration is an error at its line") {
    const std::string text =
        "<vehicle>\n<container name=\"p\" rate_hz=\"10\">\n"
        "<component type=\"Path_Executor\" lookahead_m=\"5000\"/>\n"
        "<component type=\"Task_Planner\" particles=\"2.5\"/>\n</container></vehicle>";
    Diagnostics d;
    InMemoryBus bus;
    test::buildVehicle(text, bus, d);
    const auto lines = test::linesOf(d);
    REQUIRE(lines.size() == 2);
    CHECK(lines[0] == "v.xml:3: Path_Executor: lookahead_m=5000 is out of range [1, 500] m");
    CHECK(lines[1] == "v.xml:4: Task_Planner: particles='2.5' is not an integer");
  }

  TEST_CASE("a handler runs at the time of the tick that handles it") {
    InMemoryBus bus;
    Container container("c", 10, bus, Channels());
    int builds = 0;
    auto probe = std::make_unique<Probe>("Probe", container.context(), builds);
    Probe& p = *probe;
    container.add(std::move(probe));
    container.tick(0);
    depth_t d{};
    d.depth_m = 3;
    bus.send("DEPTH", d);
    container.tick(100'000);
    REQUIRE(p.handled_at.size() == 1);
    CHECK(p.handled_at[0] == 100'000);
  }

  TEST_CASE("a latched message is re-sent every second until superseded, and receivers drop the repeats") {
    InMemoryBus bus;
    Container sender("s", 10, bus, Channels());
    Container receiver("r", 10, bus, Channels());
    int builds = 0;
    auto a = std::make_unique<Probe>("A", sender.context(), builds);
    auto b = std::make_unique<Probe>("B", receiver.context(), builds);
    Probe& pa = *a;
    Probe& pb = *b;
    sender.add(std::move(a));
    receiver.add(std::move(b));
    test::Capture<plan_status_t> wire(bus, "PLAN_STATUS");
    sender.tick(0);
    pa.latch(1);
    for (TimeUs t = 100'000; t <= 3'000'000; t += 100'000) {
      sender.tick(t);
      receiver.tick(t);
    }
    CHECK(wire.messages().size() == 4);  // sent at 0, re-sent at 1, 2 and 3 s
    CHECK(pb.plans_seen == 1);
    CHECK(pa.plans_seen == 1);           // its own subscription drops its own repeats too
    pa.latch(2);                         // supersedes: the next one is new, then repeated
    for (TimeUs t = 3'100'000; t <= 5'000'000; t += 100'000) {
      sender.tick(t);
      receiver.tick(t);
    }
    CHECK(pb.plans_seen == 2);
    CHECK(wire.messages().back().mission == 2);
  }

  TEST_CASE("RESET clears a component's own data; RESTART rebuilds it; a stale repeat is ignored") {
    InMemoryBus bus;
    Container container("c", 10, bus, Channels());
    int builds = 0;
    container.add([&builds](ComponentContext& context) { return std::make_unique<Probe>("Probe", context, builds); });
    auto probe = [&] { return static_cast<Probe*>(container.components()[0].get()); };
    container.tick(0);
    depth_t d{};
    bus.send("DEPTH", d);
    container.tick(100'000);
    CHECK(probe()->depths.size() == 1);

    bus.send("C2_COMMAND_PROBE", order("Probe", Event::Fail, 150'000));
    bus.send("C2_COMMAND_PROBE", order("Probe", Event::Reset, 160'000));
    container.tick(200'000);
    CHECK(probe()->cleared == 1);
    CHECK(probe()->depths.empty());
    CHECK(builds == 1);

    container.tick(300'000);  // INIT -> STANDBY
    bus.send("C2_COMMAND_PROBE", order("Probe", Event::Stop, 350'000));
    const auto restart = order("Probe", Event::Restart, 360'000);
    bus.send("C2_COMMAND_PROBE", restart);
    container.tick(400'000);
    CHECK(builds == 2);
    Probe* rebuilt = probe();
    CHECK(rebuilt->state() == State::Init);
    container.tick(500'000);
    CHECK(rebuilt->state() == State::Standby);
    // The Captain re-sends its last order every second; the rebuilt component must not obey the
    // RESTART that created it.
    component_command_t repeat = restart;
    repeat.reason = "repeat";  // a different message, but stamped before the component was built
    bus.send("C2_COMMAND_PROBE", repeat);
    container.tick(600'000);
    CHECK(builds == 2);
    CHECK(probe()->state() == State::Standby);
  }

  TEST_CASE("RESTART under a process runner asks for a new process instead") {
    InMemoryBus bus;
    Container container("c", 10, bus, Channels());
    container.setRestartBy(Container::RestartBy::NewProcess);
    int builds = 0;
    container.add([&builds](ComponentContext& context) { return std::make_unique<Probe>("Probe", context, builds); });
    container.tick(0);
    bus.send("C2_COMMAND_PROBE", order("Probe", Event::Stop, 10));
    bus.send("C2_COMMAND_PROBE", order("Probe", Event::Restart, 20));
    CHECK_FALSE(container.processRestartRequested());
    container.tick(100'000);
    CHECK(container.processRestartRequested());
    CHECK(builds == 1);
  }

  TEST_CASE("every component declares its interface; describe needs no network") {
    ComponentRegistry registry;
    registerVehicleComponents(registry);
    for (const std::string& type : registry.types()) {
      CAPTURE(type);
      const auto description = registry.describe(type);
      REQUIRE(description);
      CHECK_FALSE(description->summary.empty());
      CHECK_FALSE(description->interface.subscribes.empty());
      CHECK_FALSE(description->interface.publishes.empty());
      for (const auto& p : description->parameters) {
        CAPTURE(p.name);
        CHECK_FALSE(p.description.empty());
        if (p.kind == ParameterSpec::Kind::Real || p.kind == ParameterSpec::Kind::Integer)
          CHECK(p.minimum <= p.maximum);
      }
    }
    const auto executor = registry.describe("Path_Executor");
    bool publishes_thrust = false;
    for (const auto& p : executor->interface.publishes) publishes_thrust |= p.channel.name == "THRUSTER_CMD";
    CHECK(publishes_thrust);
    CHECK_FALSE(registry.describe("No_Such_Component"));
  }
}
