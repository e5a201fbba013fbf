#pragma once
#include <map>
#include <string>
#include <vector>

#include <starfish/sim_event_t.hpp>

#include "sim/sim_world.hpp"

namespace starfish::test {

// Runs a SimWorld and keeps every message it emits, by channel.
class SimRecorder {
 public:
  explicit SimRecorder(sim::SimSettings settings) : world(std::move(settings)) {}
  void runFor(double seconds) {
    const TimeUs end = world.now() + fromSeconds(seconds);
    world.advanceTo(end, [this](std::string_view channel, std::shared_ptr<const AnyMessage> m) {
      messages[std::string(channel)].push_back(std::move(m));
    });
  }
  template <class M>
  std::vector<M> all(const std::string& channel) const {
    std::vector<M> out;
    auto it = messages.find(channel);
    if (it == messages.end()) return out;
    for (const auto& m : it->second) {
      M decoded;
      if (m->extract(decoded)) out.push_back(decoded);
    }
    return out;
  }
  sim::SimWorld world;
  std::map<std::string, std::vector<std::shared_ptr<const AnyMessage>>> messages;
};

}  // namespace starfish::test
