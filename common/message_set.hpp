#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <starfish/log_header_t.hpp>

namespace starfish {

// The message set this build speaks. Changing any message type changes its LCM fingerprint and
// so the set's fingerprint: bump kMessageSetVersion and pin the new fingerprint
// (tests/test_message_set.cpp says so when they differ).
constexpr std::int32_t kMessageSetVersion = 12;
constexpr std::int64_t kMessageSetFingerprint = static_cast<std::int64_t>(0x176c2eacf20952e7);  // pinned by tests/test_message_set.cpp

struct MessageType {
  std::string name;
  std::int64_t fingerprint;
};
const std::vector<MessageType>& messageTypes();
// One number for the whole set: a hash of every type's name and fingerprint.
std::int64_t messageSetFingerprint();
// The type with this fingerprint (the first 8 bytes of an encoded message), or nullptr.
const MessageType* findMessageType(std::int64_t fingerprint);

inline constexpr const char* kLogHeaderChannel = "STARFISH_LOG_HEADER";
log_header_t logHeader(std::int64_t utime);

}  // namespace starfish
