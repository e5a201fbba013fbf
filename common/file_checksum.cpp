#include "common/file_checksum.hpp"

#include <zlib.h>

#include <algorithm>

#include "common/xml_input.hpp"

namespace starfish {

std::uint32_t crc32Of(std::string_view bytes) {
  // zlib's crc32() takes at most a uInt of bytes a call: longer input goes in pieces.
  uLong crc = crc32(0L, Z_NULL, 0);
  const auto* data = reinterpret_cast<const Bytef*>(bytes.data());
  for (std::size_t left = bytes.size(); left > 0;) {
    const auto piece = static_cast<uInt>(std::min<std::size_t>(left, 1u << 30));
    crc = crc32(crc, data, piece);
    data += piece;
    left -= piece;
  }
  return static_cast<std::uint32_t>(crc);
}

std::optional<std::uint32_t> fileCrc32(const std::string& path, Diagnostics& out) {
  const auto text = readInputFile(path, out);
  if (!text) return std::nullopt;
  return crc32Of(*text);
}

}  // namespace starfish
