#include "common/message_set.hpp"

#include <starfish/all_types.hpp>

namespace starfish {

const std::vector<MessageType>& messageTypes() {
#define STARFISH_MESSAGE_TYPE(type) MessageType{#type, type::getHash()},
  static const std::vector<MessageType> types{STARFISH_FOR_EACH_MESSAGE_TYPE(STARFISH_MESSAGE_TYPE)};
#undef STARFISH_MESSAGE_TYPE
  return types;
}

std::int64_t messageSetFingerprint() {
  std::uint64_t hash = 14695981039346656037ULL;  // FNV-1a over names and fingerprints
  for (const MessageType& type : messageTypes()) {
    for (char c : type.name) hash = (hash ^ static_cast<std::uint8_t>(c)) * 1099511628211ULL;
    for (int shift = 0; shift < 64; shift += 8)
      hash = (hash ^ ((static_cast<std::uint64_t>(type.fingerprint) >> shift) & 0xff)) * 1099511628211ULL;
  }
  return static_cast<std::int64_t>(hash);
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
