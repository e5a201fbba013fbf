#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <variant>

#include "frame.hpp"

namespace starfish::ccl {

// The JSON form of a frame (../shared/ccl/CCL.md, "JSON form"): one object, "type" naming the
// message, the spec's keys and units. Every decode error names the byte; every encode error the key.
std::variant<nlohmann::json, DecodeError> toJson(const Frame& frame);
std::variant<Frame, std::string> fromJson(const nlohmann::json& object);

// The text form: 64 hex digits, either case, white space around them allowed; else why not.
std::variant<Frame, std::string> parseHex(std::string_view text);
std::string toHex(const Frame& frame);

}  // namespace starfish::ccl
