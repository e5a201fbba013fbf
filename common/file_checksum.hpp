#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/diagnostics.hpp"

namespace starfish {

// CRC-32 as zlib, PNG and Ethernet compute it (polynomial 0xEDB88320, reflected, initial and final
// XOR 0xFFFFFFFF; check value cbf43926 for "123456789"). The vehicle reports it for the mission
// script it runs, and the operator computes it of the script it loaded (docs/acoustic.md, "Script
// check"): equal numbers mean the same bytes, barring a 1 in 2^32 chance.
std::uint32_t crc32Of(std::string_view bytes);
// The CRC-32 of a whole file's bytes; nullopt, with `FILE:0: why` in `out`, when it cannot be read.
std::optional<std::uint32_t> fileCrc32(const std::string& path, Diagnostics& out);

}  // namespace starfish
