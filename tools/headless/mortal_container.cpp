#include "mortal_container.hpp"

#include <algorithm>
#include <spdlog/spdlog.h>

namespace starfish {

MortalContainer::MortalContainer(std::unique_ptr<Container> first, Spawn spawn, std::vector<Death> deaths, MessageBus& bus)
    : spawn_(std::move(spawn)), container_(std::move(first)), deaths_(std::move(deaths)), orders_(bus) {
  std::ranges::sort(deaths_, {}, &Death::at);
  name_ = container_->name();
  period_ = container_->period();
  const Channels& channels = container_->context().channels;
  for (const auto& component : container_->components()) {
    component_names_.push_back(component->name());
    orders_.on<component_command_t>(
        channels.of(channel::kCommand, component->name()),
        [this](const component_command_t& c) {
          restart_ordered_ = restart_ordered_ || (c.event == static_cast<std::int8_t>(Event::Restart) && c.utime >= died_at_);
        },
        channel::kCommand.delivery);
  }
}

void MortalContainer::tick(TimeUs now) {
  orders_.drain();
  if (container_ && next_death_ < deaths_.size() && now >= deaths_[next_death_].at) {
    hung_ = deaths_[next_death_++].hang;
    container_.reset();  // the process is gone, and what was sent to it with it
    died_at_ = now;
    restart_ordered_ = false;
    spdlog::info("[{:.3f}] container {} {}", toSeconds(now), name_, hung_ ? "hung" : "killed");
  }
  if (!container_ && !hung_ && restart_ordered_) {
    container_ = spawn_();
    spdlog::info("[{:.3f}] container {} started again for a RESTART", toSeconds(now), name_);
  }
  if (container_) container_->tick(now);
}

}  // namespace starfish
