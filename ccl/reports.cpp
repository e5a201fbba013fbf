#include "reports.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace starfish::ccl {
namespace {
constexpr int kSlotsAt = 2, kObstacleSlots = 4, kObstacleBytes = 7, kTargetSlots = 5, kTargetBytes = 5;

void putXY(Frame& f, int offset, double x, double y) {
  putSigned(f, offset, 2, static_cast<std::int32_t>(std::round(x)));
  putSigned(f, offset + 2, 2, static_cast<std::int32_t>(std::round(y)));
}
// Unused slots are all 0xFF, in both directions.
void fillUnused(Frame& f, int from, int to) { std::fill(f.begin() + from, f.begin() + to, 0xFF); }
std::optional<DecodeError> checkCount(const Frame& f, int most, int slot_bytes, const char* what) {
  if (f[1] > most) return DecodeError{1, "count", std::to_string(f[1]) + " " + what + "; a frame holds " + std::to_string(most)};
  for (int i = kSlotsAt + f[1] * slot_bytes; i < kSlotsAt + most * slot_bytes; ++i)
    if (f[static_cast<std::size_t>(i)] != 0xFF) return DecodeError{i, "slots", "an unused slot must be all 0xff"};
  return std::nullopt;
}
}  // namespace

std::variant<Frame, std::string> encode(const Obstacles& r) {
  if (r.obstacles.size() > kObstacleSlots) return std::string("obstacles: at most 4 a frame");
  Frame f{};
  f[0] = kModeObstacles;
  f[1] = static_cast<std::uint8_t>(r.obstacles.size());
  for (std::size_t k = 0; k < r.obstacles.size(); ++k) {
    const Obstacles::Obstacle& o = r.obstacles[k];
    if (!fitsInt16(o.x) || !fitsInt16(o.y) || !std::isfinite(o.top_depth) || !std::isfinite(o.radius) || o.radius < 0)
      return std::string("obstacles: x and y must be -32768..32767 m, top_depth and radius numbers, radius not negative");
    const int at = kSlotsAt + static_cast<int>(k) * kObstacleBytes;
    putXY(f, at, o.x, o.y);
    putUnsigned(f, at + 4, 2, encodeDepth(o.top_depth));
    f[static_cast<std::size_t>(at + 6)] = static_cast<std::uint8_t>(std::min(std::round(o.radius), 255.0));
  }
  fillUnused(f, kSlotsAt + static_cast<int>(r.obstacles.size()) * kObstacleBytes, kSlotsAt + kObstacleSlots * kObstacleBytes);
  putUnsigned(f, 30, 2, static_cast<std::uint32_t>(r.sequence) & 0xFFFF);
  return f;
}

std::variant<Obstacles, DecodeError> decodeObstacles(const Frame& f) {
  if (f[0] != kModeObstacles) return DecodeError{0, "mode", "not MDAT_OBSTACLES_STARFISH (50)"};
  if (auto error = checkCount(f, kObstacleSlots, kObstacleBytes, "obstacles")) return *error;
  Obstacles r;
  for (int k = 0; k < f[1]; ++k) {
    const int at = kSlotsAt + k * kObstacleBytes;
    r.obstacles.push_back({static_cast<double>(getSigned(f, at, 2)), static_cast<double>(getSigned(f, at + 2, 2)),
                           decodeDepth(static_cast<std::uint16_t>(getUnsigned(f, at + 4, 2))),
                           static_cast<double>(f[static_cast<std::size_t>(at + 6)])});
  }
  r.sequence = static_cast<int>(getUnsigned(f, 30, 2));
  return r;
}

std::variant<Frame, std::string> encode(const Targets& r) {
  if (r.targets.size() > kTargetSlots) return std::string("targets: at most 5 a frame");
  Frame f{};
  f[0] = kModeTargets;
  f[1] = static_cast<std::uint8_t>(r.targets.size());
  for (std::size_t k = 0; k < r.targets.size(); ++k) {
    const Targets::Target& t = r.targets[k];
    if (!fitsInt16(t.x) || !fitsInt16(t.y) || t.confidence < 0 || t.confidence > 100)
      return std::string("targets: x and y must be -32768..32767 m, confidence 0..100 percent");
    const int at = kSlotsAt + static_cast<int>(k) * kTargetBytes;
    putXY(f, at, t.x, t.y);
    f[static_cast<std::size_t>(at + 4)] = static_cast<std::uint8_t>(t.confidence);
  }
  fillUnused(f, kSlotsAt + static_cast<int>(r.targets.size()) * kTargetBytes, kSlotsAt + kTargetSlots * kTargetBytes);
  putUnsigned(f, 27, 3, encodeTimeDate(r.time));
  putUnsigned(f, 30, 2, static_cast<std::uint32_t>(r.sequence) & 0xFFFF);
  return f;
}

std::variant<Targets, DecodeError> decodeTargets(const Frame& f) {
  if (f[0] != kModeTargets) return DecodeError{0, "mode", "not MDAT_TARGETS_STARFISH (51)"};
  if (auto error = checkCount(f, kTargetSlots, kTargetBytes, "targets")) return *error;
  Targets r;
  for (int k = 0; k < f[1]; ++k) {
    const int at = kSlotsAt + k * kTargetBytes;
    const int confidence = f[static_cast<std::size_t>(at + 4)];
    if (confidence > 100) return DecodeError{at + 4, "confidence", std::to_string(confidence) + " is past 100 percent"};
    r.targets.push_back({static_cast<double>(getSigned(f, at, 2)), static_cast<double>(getSigned(f, at + 2, 2)), confidence});
  }
  r.time = decodeTimeDate(getUnsigned(f, 27, 3));
  if (!isValid(r.time)) return DecodeError{27, "time", "not a time of day and date"};
  r.sequence = static_cast<int>(getUnsigned(f, 30, 2));
  return r;
}

}  // namespace starfish::ccl
