#include <doctest/doctest.h>

#include <starfish/depth_t.hpp>
#include <starfish/leak_t.hpp>

#include "common/bus.hpp"
#include "common/inbox.hpp"

using namespace starfish;

TEST_SUITE("test_bus") {
  TEST_CASE("in-memory bus queues copies in each attached inbox until drained") {
    InMemoryBus bus;
    Inbox a(bus), b(bus);
    std::vector<double> seen_a, seen_b;
    a.on<depth_t>("DEPTH", [&](const depth_t& m) { seen_a.push_back(m.depth_m); });
    b.on<depth_t>("DEPTH", [&](const depth_t& m) { seen_b.push_back(m.depth_m); });
    depth_t depth{};
    depth.depth_m = 4.5;
    bus.send("DEPTH", depth);
    depth.depth_m = 5.0;
    bus.send("DEPTH", depth);
    bus.send("OTHER", depth);
    CHECK(seen_a.empty());
    CHECK(a.drain() == 2);
    CHECK(seen_a == std::vector<double>{4.5, 5.0});
    CHECK(seen_b.empty());
    b.drain();
    CHECK(seen_b.size() == 2);
  }

  TEST_CASE("a message of the wrong type is dropped and counted, never misread") {
    InMemoryBus bus;
    Inbox inbox(bus);
    int handled = 0;
    inbox.on<depth_t>("DEPTH", [&](const depth_t&) { ++handled; });
    leak_t leak{};
    leak.section = "nose";
    bus.send("DEPTH", leak);
    inbox.drain();
    CHECK(handled == 0);
    CHECK(inbox.undecodableCount() == 1);
  }

  TEST_CASE("encoded bytes decode into the subscriber's type; corrupt bytes are rejected") {
    depth_t depth{};
    depth.utime = 77;
    depth.depth_m = 12.25;
    depth.valid = true;
    auto bytes = AnyMessage::of(depth)->encode();
    auto encoded = AnyMessage::fromBytes(bytes.data(), bytes.size(), 99);
    depth_t out{};
    REQUIRE(encoded->extract(out));
    CHECK(out.depth_m == 12.25);
    CHECK(encoded->fingerprint() == depth_t::getHash());
    bytes[0] ^= 0xFF;
    auto corrupt = AnyMessage::fromBytes(bytes.data(), bytes.size(), 99);
    CHECK_FALSE(corrupt->extract(out));
    auto truncated = AnyMessage::fromBytes(bytes.data(), 5, 99);
    CHECK_FALSE(truncated->extract(out));
  }

  TEST_CASE("an in-process message reaches every handler as the published object, not a copy") {
    InMemoryBus bus;
    Inbox a(bus), b(bus);
    depth_t sent{};
    sent.depth_m = 3.25;
    const auto message = AnyMessage::of(sent);
    std::vector<const depth_t*> seen;
    a.on<depth_t>("DEPTH", [&](const depth_t& m) { seen.push_back(&m); });
    b.on<depth_t>("DEPTH", [&](const depth_t& m) { seen.push_back(&m); });
    bus.publish("DEPTH", message);
    a.drain();
    b.drain();
    REQUIRE(seen.size() == 2);
    CHECK(seen[0] == message->as<depth_t>());
    CHECK(seen[1] == message->as<depth_t>());
    CHECK(message->as<leak_t>() == nullptr);
    const auto bytes = message->encode();
    CHECK(AnyMessage::fromBytes(bytes.data(), bytes.size(), 0)->as<depth_t>() == nullptr);
  }

  TEST_CASE("taps see every message with its channel; detached inboxes get nothing") {
    InMemoryBus bus;
    std::vector<std::string> channels;
    bus.addTap([&](const std::string& channel, const AnyMessage&) { channels.push_back(channel); });
    auto inbox = std::make_unique<Inbox>(bus);
    inbox->on<depth_t>("DEPTH", [](const depth_t&) {});
    inbox.reset();
    bus.send("DEPTH", depth_t{});
    CHECK(channels == std::vector<std::string>{"DEPTH"});
  }
}
