#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "ccl/json.hpp"
#include "commands.hpp"

namespace starfish::cli {
namespace {

// `starfish ccl decode HEX`: the frame as JSON (../shared/ccl/CCL.md); a bad frame names its byte.
int runDecode(const std::string& hex) {
  const auto frame = ccl::parseHex(hex);
  if (const auto* why = std::get_if<std::string>(&frame)) {
    std::cerr << "starfish ccl decode: " << *why << "\n";
    return kExitBadInput;
  }
  const auto json = ccl::toJson(std::get<ccl::Frame>(frame));
  if (const auto* error = std::get_if<ccl::DecodeError>(&json)) {
    std::cerr << "starfish ccl decode: " << error->str() << "\n";
    return kExitBadInput;
  }
  std::cout << std::get<nlohmann::json>(json).dump(2) << "\n";
  return 0;
}

// `starfish ccl encode JSON` (or `-`, standard input): the 64-hex-digit frame; a bad key is named.
int runEncode(const std::string& argument) {
  const std::string text = argument == "-" ? std::string(std::istreambuf_iterator<char>(std::cin), {}) : argument;
  const nlohmann::json object = nlohmann::json::parse(text, nullptr, false);
  if (object.is_discarded()) {
    std::cerr << "starfish ccl encode: not JSON\n";
    return kExitBadInput;
  }
  const auto frame = ccl::fromJson(object);
  if (const auto* why = std::get_if<std::string>(&frame)) {
    std::cerr << "starfish ccl encode: " << *why << "\n";
    return kExitBadInput;
  }
  std::cout << ccl::toHex(std::get<ccl::Frame>(frame)) << "\n";
  return 0;
}

}  // namespace

void addCclCommand(CLI::App& app, Runner& run) {
  CLI::App* ccl = app.add_subcommand("ccl", "CCL frames: decode and encode (../shared/ccl/CCL.md)");
  ccl->require_subcommand(1);
  auto text = std::make_shared<std::string>();
  CLI::App* decode = ccl->add_subcommand("decode", "print a 32-byte frame (64 hex digits) as JSON");
  decode->add_option("HEX", *text, "the frame")->required();
  decode->callback([&run, text] { run = [text] { return runDecode(*text); }; });
  CLI::App* encode = ccl->add_subcommand("encode", "print the frame of a JSON object (or - for standard input)");
  encode->add_option("JSON", *text, "the frame as JSON, or - to read it from standard input")->required();
  encode->callback([&run, text] { run = [text] { return runEncode(*text); }; });
}

}  // namespace starfish::cli
