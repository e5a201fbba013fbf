#include "console_session.hpp"

#include <stdexcept>

#include "common/channels.hpp"

namespace starfish {
namespace {
std::unique_ptr<LcmBus> openBus(const std::string& url, const char* what) {
  try {
    return std::make_unique<LcmBus>(url);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(what) + " " + url + ": " + e.what());
  }
}
}  // namespace

ConsoleSession::ConsoleSession(const Settings& settings, QObject* parent) : QObject(parent), settings_(settings) {
  bus_ = openBus(settings.lcm_url, "--lcm-url");
  link_ = std::make_unique<OperatorLink>(*bus_, settings.link);
  clock_ = std::make_unique<OperatorClock>(*bus_);
  link_->observe([this](const OperatorLink::LinkFrame& f) {
    history_.onFrame(f, link_->picture());
    heard_ = true;
  });
  if (!settings.truth_url.empty()) {
    truth_bus_ = openBus(settings.truth_url, "--truth-url");
    truth_inbox_ = std::make_unique<Inbox>(*truth_bus_);
    truth_inbox_->on(Channels(settings.truth_prefix), channel::kGroundTruth, [this](const ground_truth_t& m) {
      history_.onTruth({toSeconds(m.utime), m.position_m[0], m.position_m[1]});
      heard_ = true;
    });
    truth_bus_->start();
  }
  bus_->start();
  connect(&timer_, &QTimer::timeout, this, &ConsoleSession::tick);
  timer_.start(50);
}

ConsoleSession::~ConsoleSession() {
  timer_.stop();
  bus_->stop();
  if (truth_bus_) truth_bus_->stop();
}

int ConsoleSession::send(const ccl::Command& command) {
  const int id = link_->send(command, clock_->now());
  emit changed();
  return id;
}

void ConsoleSession::tick() {
  if (truth_inbox_) truth_inbox_->drain();
  link_->tick(clock_->now());
  if (heard_) emit changed();
  heard_ = false;
}

}  // namespace starfish
