#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/container.hpp"

namespace starfish {

// A container whose process can die in the lockstep run: `--fault kill:COMPONENT@T` kills it at T,
// and it neither reads nor sends again. Standing in for `starfish launch`'s supervisor, which
// starts a new process for a RESTART, a RESTART ordered to one of its components then starts it
// anew from its configuration. `hang:COMPONENT@T` stops it for good: a hung process reads no order.
class MortalContainer final : public Tickable {
 public:
  using Spawn = std::function<std::unique_ptr<Container>()>;
  struct Death {
    TimeUs at;
    bool hang;
  };
  // `first` is the container as built at the start; `spawn` builds it again.
  MortalContainer(std::unique_ptr<Container> first, Spawn spawn, std::vector<Death> deaths, MessageBus& bus);
  void tick(TimeUs now) override;
  TimeUs period() const override { return period_; }
  const std::string& name() const override { return name_; }
  const std::vector<std::string>& componentNames() const { return component_names_; }

 private:
  Spawn spawn_;
  std::unique_ptr<Container> container_;  // null while dead
  std::vector<Death> deaths_;             // in time order; those before next_death_ have happened
  std::size_t next_death_ = 0;
  bool hung_ = false;
  bool restart_ordered_ = false;
  TimeUs died_at_ = -1;
  std::string name_;
  TimeUs period_;
  std::vector<std::string> component_names_;
  Inbox orders_;  // its components' C2_COMMAND channels, heard by the supervisor while it is dead
};

}  // namespace starfish
