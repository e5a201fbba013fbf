#pragma once
#include <atomic>
#include <functional>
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

// Builds a component from its configuration; kept so that RESTART can build it again.
using ComponentBuilder = std::function<std::unique_ptr<C2Component>(ComponentContext&)>;

// Thesis 4.3: a heartbeat that ticks its components once each, in order. Its inbox is drained
// first, so every SET handler runs on the container's own thread, at this tick's time.
class Container final : public Tickable {
 public:
  // What RESTART does: rebuild the component in this process, or ask for a new process
  // (`starfish container` under `starfish launch`).
  enum class RestartBy { Rebuild, NewProcess };

  Container(std::string name, double rate_hz, MessageBus& bus, Channels channels);
  void add(ComponentBuilder builder);
  // A component that RESTART can only reset, not rebuild (tests, hand-made components).
  void add(std::unique_ptr<C2Component> component);
  ComponentContext& context() { return context_; }
  void tick(TimeUs now) override;
  TimeUs period() const override { return period_; }
  const std::string& name() const override { return name_; }
  const std::vector<std::unique_ptr<C2Component>>& components() const { return components_; }
  void setRestartBy(RestartBy how) { restart_by_ = how; }
  // NewProcess only: a component was ordered to RESTART; the runner should replace the process.
  bool processRestartRequested() const { return process_restart_requested_.load(); }

 private:
  void rebuildWhereAsked();

  std::string name_;
  TimeUs period_;
  Inbox inbox_;
  ComponentContext context_;
  std::vector<std::unique_ptr<C2Component>> components_;
  std::vector<ComponentBuilder> builders_;  // empty where the component cannot be rebuilt
  RestartBy restart_by_ = RestartBy::Rebuild;
  std::atomic<bool> process_restart_requested_{false};  // read by the runner's thread
};

}  // namespace starfish
