#include "common/channels.hpp"

#include <cctype>

namespace starfish {

std::string Channels::of(std::string_view base, std::string_view component) const {
  std::string name = prefix_ + std::string(base);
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
