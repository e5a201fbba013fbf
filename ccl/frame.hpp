#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace starfish::ccl {

// One CCL frame: exactly 32 bytes, byte 0 the message mode (../shared/ccl/CCL.md).
inline constexpr std::size_t kFrameBytes = 32;
using Frame = std::array<std::uint8_t, kFrameBytes>;

// Why a frame does not decode: the byte offset and the field it belongs to.
struct DecodeError {
  int offset = 0;
  std::string field, problem;
  std::string str() const { return "byte " + std::to_string(offset) + " (" + field + "): " + problem; }
};

// Little-endian field access at a byte offset (CCL's byte order), unsigned and two's complement.
std::uint32_t getUnsigned(const Frame& frame, int offset, int bytes);
std::int32_t getSigned(const Frame& frame, int offset, int bytes);
void putUnsigned(Frame& frame, int offset, int bytes, std::uint32_t value);  // the low `bytes` bytes
void putSigned(Frame& frame, int offset, int bytes, std::int32_t value);
// A local coordinate the int16 metres of a frame can carry once rounded (-32768..32767).
bool fitsInt16(double metres);

}  // namespace starfish::ccl
