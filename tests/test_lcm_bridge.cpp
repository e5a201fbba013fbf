#include <doctest/doctest.h>

#include <chrono>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <starfish/modem_frame_t.hpp>
#include <thread>

#include "common/lcm_bridge.hpp"
#include "test_support.hpp"

using namespace starfish;

namespace {

const std::string kUrl = test::lcmUrl(131);  // this test's own port

modem_frame_t frameFrom(int source) {
  modem_frame_t f{};
  f.utime = 111;
  f.source = static_cast<std::int16_t>(source);
  f.destination = 1;
  f.data[0] = 14;
  return f;
}

// The program outside: an LCM of its own on the same network, hearing every channel.
struct Outside {
  lcm::LCM lcm{kUrl};
  std::vector<std::pair<std::string, modem_frame_t>> heard;
  Outside() {
    REQUIRE(lcm.good());
    lcm_subscribe(lcm.getUnderlyingLCM(), ".*", &Outside::onMessage, this);
  }
  static void onMessage(const lcm_recv_buf_t* buffer, const char* channel, void* user) {
    modem_frame_t f{};
    f.decode(buffer->data, 0, static_cast<int>(buffer->data_size));
    static_cast<Outside*>(user)->heard.emplace_back(channel, f);
  }
  // Handles what arrives until `count` messages have (at most test::kEventCap_s), then for
  // `after` seconds more, for a copy that must not come.
  void listenFor(std::size_t count, double after = 0.3) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(test::kEventCap_s);
    while (heard.size() < count && std::chrono::steady_clock::now() < end) lcm.handleTimeout(20);
    for (const auto quiet = std::chrono::steady_clock::now() + std::chrono::duration<double>(after);
         std::chrono::steady_clock::now() < quiet;)
      lcm.handleTimeout(20);
  }
};

// Ticks the bridge at sim time `now` until `done` (at most test::kEventCap_s), then for 0.3 s more,
// for what must not come.
void tickUntil(LcmBridge& bridge, TimeUs now, const std::function<bool()>& done) {
  const auto tickFor = [&](std::chrono::steady_clock::time_point end, bool until_done) {
    while (std::chrono::steady_clock::now() < end && !(until_done && done())) {
      bridge.tick(now);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  };
  tickFor(std::chrono::steady_clock::now() + std::chrono::seconds(static_cast<int>(test::kEventCap_s)), true);
  tickFor(std::chrono::steady_clock::now() + std::chrono::milliseconds(300), false);
}

}  // namespace

TEST_SUITE("test_lcm_bridge") {
  TEST_CASE("the bridge carries the prefixed channels both ways and sends nothing back where it came from") {
    InMemoryBus local;
    std::vector<std::pair<std::string, std::int64_t>> published_locally;  // channel, AnyMessage::utime
    local.addTap([&](const std::string& channel, const AnyMessage& m) { published_locally.emplace_back(channel, m.utime()); });
    test::Capture<modem_frame_t> rx(local, "MOTHERSHIP_MODEM_RX"), tx(local, "MOTHERSHIP_MODEM_TX");
    LcmBridge bridge(local, kUrl, "MOTHERSHIP_");
    Outside outside;

    // In process -> LCM: the prefixed channel only.
    local.send("MOTHERSHIP_MODEM_RX", frameFrom(2));
    local.send("MODEM_RX", frameFrom(3));  // the vehicle's network: not the bridge's to carry
    outside.listenFor(1);
    REQUIRE(outside.heard.size() == 1);
    CHECK(outside.heard[0].first == "MOTHERSHIP_MODEM_RX");
    CHECK(outside.heard[0].second.source == 2);
    // Its own datagram comes back to the bridge, which drops it.
    tickUntil(bridge, 5'000'000, [&] { return bridge.stats().echoes_dropped == 1; });
    CHECK(rx.messages().size() == 1);
    CHECK(bridge.stats().sent == 1);
    CHECK(bridge.stats().echoes_dropped == 1);
    CHECK(bridge.stats().received == 0);

    // LCM -> in process, stamped with the in-process time, and not sent out again.
    outside.heard.clear();
    const modem_frame_t command = frameFrom(7);
    outside.lcm.publish("MOTHERSHIP_MODEM_TX", &command);
    tickUntil(bridge, 6'000'000, [&] { return bridge.stats().received == 1; });
    REQUIRE(tx.messages().size() == 1);
    CHECK(tx.messages()[0].source == 7);
    CHECK(published_locally.back() == std::pair<std::string, std::int64_t>{"MOTHERSHIP_MODEM_TX", 6'000'000});
    outside.listenFor(1);
    CHECK(outside.heard.size() == 1);  // LCM's loopback of its own publish, and no second copy from the bridge
    CHECK(bridge.stats().sent == 1);
    CHECK(bridge.stats().received == 1);
  }

  TEST_CASE("a bad LCM URL is an error naming it") {
    InMemoryBus local;
    CHECK_THROWS_WITH_AS(LcmBridge(local, "nosuch://x", "MOTHERSHIP_"), "cannot open LCM at 'nosuch://x'", std::runtime_error);
  }
}
