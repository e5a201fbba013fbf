#include "common/container.hpp"

#include <cmath>
#include <spdlog/spdlog.h>
#include <stdexcept>

namespace starfish {

Container::Container(std::string name, double rate_hz, MessageBus& bus, Channels channels)
    : name_(std::move(name)),
      period_(rate_hz > 0 && std::isfinite(rate_hz) ? fromSeconds(1.0 / rate_hz) : 0),
      inbox_(bus),
      context_{bus, inbox_, std::move(channels)} {
  if (period_ <= 0) throw std::invalid_argument("container " + name_ + ": rate_hz must be positive");
}

void Container::add(ComponentBuilder builder) {
  components_.push_back(builder(context_));
  builders_.push_back(std::move(builder));
}

void Container::add(std::unique_ptr<C2Component> component) {
  components_.push_back(std::move(component));
  builders_.emplace_back();
}

void Container::tick(TimeUs now) {
  if (process_restart_requested_.load()) return;  // nothing more from this process: it is replaced
  for (auto& component : components_) component->beginTick(now);
  inbox_.drain();
  for (auto& component : components_) component->tick(now);
  rebuildWhereAsked();
}

void Container::rebuildWhereAsked() {
  for (std::size_t i = 0; i < components_.size(); ++i) {
    if (!components_[i]->wantsRebuild()) continue;
    if (restart_by_ == RestartBy::NewProcess) {
      process_restart_requested_ = true;
      return;
    }
    if (!builders_[i]) {  // cleared when it entered INIT; nothing to rebuild it from
      components_[i]->carryOnAfterRestart();
      continue;
    }
    const std::string name = components_[i]->name();
    components_[i].reset();  // forgets its handlers before the new one registers its own
    components_[i] = builders_[i](context_);
    spdlog::info("{}: {} rebuilt from its configuration", name_, name);
  }
}

}  // namespace starfish
