#include "common/message_set.hpp"

#include <starfish/all_types.hpp>

#include "common/hash.hpp"

namespace starfish {

const std::vector<MessageType>& messageTypes() {
#define STARFISH_MESSAGE_TYPE(type) MessageType{#type, type::getHash()},
  static const std::vector<MessageType> types{STARFISH_FOR_EACH_MESSAGE_TYPE(STARFISH_MESSAGE_TYPE)};
#undef STARFISH_MESSAGE_TYPE
  return types;
}

std::int64_t messageSetFingerprint() {
  Fnv1a hash;  // over names and fingerprints, each fingerprint least significant byte first
  for (const MessageType& type : messageTypes()) {
    hash.add(type.name.data(), type.name.size());
    std::uint8_t bytes[8];
    for (int i = 0; i < 8; ++i) bytes[i] = static_cast<std::uint8_t>(static_cast<std::uint64_t>(type.fingerprint) >> (8 * i));
    hash.add(bytes, sizeof bytes);
  }
  return static_cast<std::int64_t>(hash.value());
}

const MessageType* findMessageType(std::int64_t fingerprint) {
  for (const MessageType& type : messageTypes())
    if (type.fingerprint == fingerprint) return &type;
  return nullptr;
}

log_header_t logHeader(std::int64_t utime) {
  log_header_t header;
  header.utime = utime;
  header.message_set_version = kMessageSetVersion;
  header.writer = "starfish";
  for (const MessageType& type : messageTypes()) {
    header.type_names.push_back(type.name);
    header.fingerprints.push_back(type.fingerprint);
  }
  header.type_count = static_cast<std::int16_t>(header.type_names.size());
  return header;
}

}  // namespace starfish
