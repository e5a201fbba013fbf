#include "common/container.hpp"

#include <cmath>
#include <stdexcept>

namespace starfish {

Container::Container(std::string name, double rate_hz, MessageBus& bus, Channels channels)
    : name_(std::move(name)),
      period_(rate_hz > 0 && std::isfinite(rate_hz) ? fromSeconds(1.0 / rate_hz) : 0),
      inbox_(bus),
      context_{bus, inbox_, std::move(channels)} {
  if (period_ <= 0) throw std::invalid_argument("container " + name_ + ": rate_hz must be positive");
}

void Container::add(std::unique_ptr<C2Component> component) { components_.push_back(std::move(component)); }

void Container::tick(TimeUs now) {
  inbox_.drain();
  for (auto& component : components_) component->tick(now);
}

}  // namespace starfish
