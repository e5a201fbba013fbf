#pragma once
#include <memory>
#include <string>
#include <vector>

#include "common/component.hpp"

namespace starfish {

// Anything a scheduler ticks at a fixed period: containers, and the simulator.
class Tickable {
 public:
  virtual ~Tickable() = default;
  virtual void tick(TimeUs now) = 0;
  virtual TimeUs period() const = 0;
  virtual const std::string& name() const = 0;
};

// Thesis 4.3: a heartbeat that ticks its components once each, in order. Its inbox is drained
// first, so every SET handler runs on the container's own thread.
class Container final : public Tickable {
 public:
  Container(std::string name, double rate_hz, MessageBus& bus, Channels channels);
  void add(std::unique_ptr<C2Component> component);
  ComponentContext& context() { return context_; }
  void tick(TimeUs now) override;
  TimeUs period() const override { return period_; }
  const std::string& name() const override { return name_; }
  const std::vector<std::unique_ptr<C2Component>>& components() const { return components_; }

 private:
  std::string name_;
  TimeUs period_;
  Inbox inbox_;
  ComponentContext context_;
  std::vector<std::unique_ptr<C2Component>> components_;
};

}  // namespace starfish
