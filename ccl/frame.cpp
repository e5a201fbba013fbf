#include "frame.hpp"

#include <cmath>

namespace starfish::ccl {

std::uint32_t getUnsigned(const Frame& frame, int offset, int bytes) {
  std::uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = v << 8 | frame[static_cast<std::size_t>(offset + i)];
  return v;
}

std::int32_t getSigned(const Frame& frame, int offset, int bytes) {
  const std::uint32_t v = getUnsigned(frame, offset, bytes);
  const std::uint32_t sign = 1u << (8 * bytes - 1);
  return static_cast<std::int32_t>(static_cast<std::int64_t>(v ^ sign) - static_cast<std::int64_t>(sign));  // sign-extends
}

void putUnsigned(Frame& frame, int offset, int bytes, std::uint32_t value) {
  for (int i = 0; i < bytes; ++i) frame[static_cast<std::size_t>(offset + i)] = static_cast<std::uint8_t>(value >> (8 * i));
}

void putSigned(Frame& frame, int offset, int bytes, std::int32_t value) {
  putUnsigned(frame, offset, bytes, static_cast<std::uint32_t>(value));
}

bool fitsInt16(double metres) { return std::isfinite(metres) && std::round(metres) >= -32768 && std::round(metres) <= 32767; }

}  // namespace starfish::ccl
