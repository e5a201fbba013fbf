#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "common/bus.hpp"
#include "common/container.hpp"

namespace starfish {

// Joins an in-process bus to a real LCM network, both ways, for the channels whose names start
// with `prefix`: what is published in process goes out on LCM, and what other processes publish
// there is published in process. Nothing goes back where it came from: our own datagrams, which
// LCM loops back, are dropped by their hash (EchoFilter), and a message brought in is not sent out
// again. Used by `starfish sim --mothership-url` so that an operator outside the process joins the
// simulated mothership's network.
//
// Messages brought in are published on the caller's thread during tick(), stamped with its time
// (the in-process clock, so a log of the run stays in one time base), as encoded bytes that each
// subscriber decodes into its own type: the bridge needs to know no message type.
class LcmBridge final : public Tickable {
 public:
  struct Stats {
    std::uint64_t sent = 0;            // in-process messages put on LCM
    std::uint64_t received = 0;        // messages from other processes published in process
    std::uint64_t echoes_dropped = 0;  // our own datagrams coming back
  };

  // Throws std::runtime_error naming the URL when LCM cannot be opened.
  LcmBridge(InMemoryBus& local, const std::string& url, const std::string& prefix);
  ~LcmBridge() override;
  LcmBridge(const LcmBridge&) = delete;
  LcmBridge& operator=(const LcmBridge&) = delete;

  // Publishes in process what has arrived from LCM since the last tick, without waiting.
  void tick(TimeUs now) override;
  TimeUs period() const override { return 20'000; }
  const std::string& name() const override { return name_; }
  Stats stats() const;

 private:
  struct Network;  // shared with the bus's tap, which can outlive the bridge (taps are never removed)
  std::shared_ptr<Network> network_;
  std::string name_ = "lcm_bridge";
};

}  // namespace starfish
