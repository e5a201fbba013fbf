#pragma once
#include <QObject>
#include <QTimer>
#include <memory>
#include <string>

#include "common/inbox.hpp"
#include "common/lcm_bus.hpp"
#include "console_history.hpp"
#include "operator/backend/operator_clock.hpp"
#include "operator/backend/operator_link.hpp"

namespace starfish {

// The console's connection: the operator link on the mothership's LCM network, ticked from the Qt
// event loop, and, when the operator names it, the simulator's vehicle network for the truth.
class ConsoleSession final : public QObject {
  Q_OBJECT

 public:
  struct Settings {
    std::string lcm_url;      // the mothership's network
    std::string truth_url;    // the simulator's vehicle network; "" = no truth
    std::string truth_prefix; // the vehicle's channel prefix there
    OperatorLink::Settings link;
  };
  // Throws std::runtime_error naming the URL that LCM refused.
  explicit ConsoleSession(const Settings& settings, QObject* parent = nullptr);
  ~ConsoleSession() override;

  int send(const ccl::Command& command);
  const OperatorLink& link() const { return *link_; }
  const ConsoleHistory& history() const { return history_; }
  const OperatorLink::Settings& linkSettings() const { return settings_.link; }
  TimeUs now() { return clock_->now(); }
  bool simulatedTime() { return clock_->simulated(); }
  bool showsTruth() const { return truth_bus_ != nullptr; }

 signals:
  void changed();  // after a tick that brought or sent something

 private:
  void tick();

  Settings settings_;
  std::unique_ptr<LcmBus> bus_, truth_bus_;
  std::unique_ptr<OperatorLink> link_;
  std::unique_ptr<OperatorClock> clock_;
  std::unique_ptr<Inbox> truth_inbox_;
  ConsoleHistory history_;
  QTimer timer_;
  bool heard_ = false;  // this tick brought or sent a frame, or truth
};

}  // namespace starfish
