#include "common/channels.hpp"

#include <cctype>

namespace starfish {

std::string_view nameOf(Delivery delivery) {
  switch (delivery) {
    case Delivery::Periodic: return "periodic";
    case Delivery::Latched: return "latched";
    case Delivery::Acknowledged: return "acknowledged";
    case Delivery::RequestReply: return "request/reply";
    case Delivery::BestEffort: return "best effort";
  }
  return "unknown";
}

std::vector<ChannelInfo> allChannels() {
  using namespace channel;
  return {kDepth.info(),          kAltimeter.info(),    kAttitude.info(),       kImu.info(),
          kDvl.info(),            kGps.info(),          kSonar.info(),          kLeak.info(),
          kTemperature.info(),    kBattery.info(),      kActuators.info(),      kThrusterCmd.info(),
          kFinCmd.info(),         kBallastRelease.info(), kPowerCut.info(),     kActuatorInhibit.info(), kNavState.info(),
          kOperatorCommand.info(), kOperatorReply.info(), kAcousticLink.info(), kMissionTasks.info(), kMissionPath.info(),   kMissionState.info(),
          kMissionCommand.info(), kPlanStatus.info(),   kLegProgress.info(),    kObstacles.info(),
          kPathObstacles.info(),  kChartRoom.info(),  kReplanRequest.info(),  kPathModification.info(), kHealth.info(),  kSafetyAction.info(),       kPayloadCmd.info(),     kPayloadState.info(),   kPayloadFault.info(),   kSideScan.info(),
          kSeabedTargets.info(),     kModemTx.info(),
          kModemRx.info(),        kBeaconTx.info(),     kModemStats.info(),   kSimClock.info(),     kGroundTruth.info(),    kSimTargets.info(),  kEvents.info(),
          kStatus.info(),         kCommand.info(),      kRequest.info(),        kReply.info()};
}

std::string Channels::member(std::string_view prefix, std::string_view component) const {
  std::string name = prefix_ + std::string(prefix);
  for (char c : component) name += static_cast<char>(std::isalnum(static_cast<unsigned char>(c)) ? std::toupper(c) : '_');
  return name;
}

bool isValidChannelName(std::string_view name) {
  if (name.empty() || name.size() > 63) return false;
  for (char c : name)
    if (!(std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_'))
      return false;
  return true;
}

}  // namespace starfish
