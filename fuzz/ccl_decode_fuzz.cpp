// libFuzzer target (issue 11): the CCL decoder on any bytes never crashes nor reads out of bounds
// (built with ASan and UBSan), and a frame that decodes encodes back to one that decodes to the
// same JSON: decode(encode(decode(bytes))) = decode(bytes).
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "ccl/json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size != starfish::ccl::kFrameBytes) {
    // Any other length goes through the text form, as `starfish ccl decode` reads it.
    (void)starfish::ccl::parseHex(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
  }
  starfish::ccl::Frame frame;
  std::memcpy(frame.data(), data, size);
  const auto json = starfish::ccl::toJson(frame);
  if (!std::holds_alternative<nlohmann::json>(json)) return 0;
  const auto again = starfish::ccl::fromJson(std::get<nlohmann::json>(json));
  if (!std::holds_alternative<starfish::ccl::Frame>(again)) std::abort();  // what decodes must encode
  const auto back = starfish::ccl::toJson(std::get<starfish::ccl::Frame>(again));
  if (!std::holds_alternative<nlohmann::json>(back) || std::get<nlohmann::json>(back) != std::get<nlohmann::json>(json)) std::abort();
  return 0;
}
