// The JSON and hex forms of CCL frames (../shared/ccl/CCL.md, "JSON form") and `starfish ccl`:
// every message type through JSON and back, and bad input named word for word with exit 2.
#include <doctest/doctest.h>

#include <algorithm>

#include "ccl/json.hpp"
#include "test_support.hpp"

using namespace starfish;
using nlohmann::json;

TEST_SUITE("test_ccl_json") {
  TEST_CASE("every message type: JSON to frame to JSON keeps the spec's keys and the values within resolution") {
    const json frames[] = {
        {{"type", "MDAT_STATE"}, {"latitude", -33.5}, {"longitude", 151.2}, {"depth", 12.3}, {"mission_mode", 6}, {"battery_percent", 77}},
        {{"type", "MDAT_COMMAND"}, {"message_id", 9}, {"command", "MODIFY_PATH"}, {"first_index", 2},
         {"waypoints", {{{"x", -300}, {"y", 1200}, {"depth", 8}}}}},
        {{"type", "MDAT_ERROR"}, {"text", "id 9 refused: on land"}},
        {{"type", "MDAT_STATUS_STARFISH"}, {"latitude", 1.3171}, {"longitude", 103.7482}, {"vehicle_mode", "aborting"},
         {"abort_mode", "start"}, {"leg", 3}, {"altitude", 4.5}, {"thruster", -20}},
        {{"type", "MDAT_CURRENT_PATH"}, {"leg", 1}, {"waypoints", {{{"x", 1}, {"y", 2}, {"depth", 3}}, {{"x", 4}, {"y", 5}, {"depth", 6}}}}},
        {{"type", "MDAT_OBSTACLES_STARFISH"}, {"obstacles", {{{"x", 150}, {"y", 2}, {"top_depth", 15}, {"radius", 5}}}}, {"sequence", 4}},
        {{"type", "MDAT_TARGETS_STARFISH"}, {"targets", {{{"x", 200}, {"y", 12}, {"confidence", 88}}}}, {"sequence", 1}},
    };
    for (const json& in : frames) {
      CAPTURE(in.dump());
      const auto frame = ccl::fromJson(in);
      REQUIRE(std::holds_alternative<ccl::Frame>(frame));
      const auto out = ccl::toJson(std::get<ccl::Frame>(frame));
      REQUIRE(std::holds_alternative<json>(out));
      const json& back = std::get<json>(out);
      for (const auto& [key, value] : in.items()) {
        const std::string& shown_key = key;  // clang 14 cannot capture a structured binding
        CAPTURE(shown_key);
        REQUIRE(back.contains(key));
        if (value.is_number()) CHECK(back[key].get<double>() == doctest::Approx(value.get<double>()).epsilon(1e-4));
        else CHECK(back[key] == value);
      }
    }
  }

  TEST_CASE("hex: upper case and white space are read; any other length or digit is refused, naming the byte") {
    const std::string hex = "0B070300020000000000FFFF00000000FFFF00000000FFFF00000000FFFF0000";
    const auto frame = ccl::parseHex("  " + hex + "\n");
    REQUIRE(std::holds_alternative<ccl::Frame>(frame));
    std::string lower = hex;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    CHECK(ccl::toHex(std::get<ccl::Frame>(frame)) == lower);
    CHECK(std::get<std::string>(ccl::parseHex("0b07")) == "expected 64 hex digits (32 bytes), got 4 characters");
    std::string bad = lower;
    bad[9] = 'g';
    CHECK(std::get<std::string>(ccl::parseHex(bad)) == "byte 4: 'g' is not a hex digit");
  }

  TEST_CASE("starfish ccl decode and encode: one line naming the byte or the key, exit 2") {
    const std::string ccl = test::starfishBinary() + " ccl ";
    const std::string start = "0b070300020000000000ffff00000000ffff00000000ffff00000000ffff0000";
    auto r = test::runCommand(ccl + "decode " + start);
    CHECK(r.exit_code == 0);
    CHECK(r.output.find("\"command\": \"START\"") != std::string::npos);
    r = test::runCommand(ccl + "encode '{\"type\":\"MDAT_COMMAND\",\"message_id\":7,\"command\":\"START\",\"mission\":2}'");
    CHECK(r.exit_code == 0);
    CHECK(r.output == start + "\n");
    r = test::runCommand("echo '{\"type\":\"MDAT_ERROR\",\"text\":\"hi\"}' | " + ccl + "encode -");
    CHECK(r.output == "0f6869" + std::string(58, '0') + "\n");
    const std::pair<std::string, std::string> cases[] = {
        {"decode 0b07", "starfish ccl decode: expected 64 hex digits (32 bytes), got 4 characters\n"},
        {"decode 99" + std::string(62, '0'), "starfish ccl decode: byte 0 (mode): unknown message mode 153\n"},
        {"decode 0b00" + start.substr(4), "starfish ccl decode: byte 1 (message_id): 0 is not a message id (1..255)\n"},
        {"encode '{\"type\":\"MDAT_STATUS_STARFISH\",\"depth\":\"deep\"}'", "starfish ccl encode: key 'depth': must be a number\n"},
        {"encode '{\"type\":\"MDAT_COMMAND\",\"message_id\":7,\"command\":\"DANCE\"}'", "starfish ccl encode: key 'command': 'DANCE' is not a command\n"},
        {"encode '{\"type\":\"MDAT_NOTHING\"}'", "starfish ccl encode: key 'type': 'MDAT_NOTHING' is not a message type\n"},
        {"encode 'not json'", "starfish ccl encode: not JSON\n"},
    };
    for (const auto& [args, expected] : cases) {
      const std::string& shown_args = args;  // clang 14 cannot capture a structured binding
      CAPTURE(shown_args);
      r = test::runCommand(ccl + args);
      CHECK(r.exit_code == 2);
      CHECK(r.output == expected);
    }
  }
}
