// libFuzzer target (issue 13): `starfish sim`'s argument parser on any argument list (the input's
// NUL-separated words) never crashes, hangs or overflows a number (ASan, UBSan, float-cast-
// overflow), and ends in one of two ways: parsed options or --help (0), or exit 2 with a message.
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "tools/starfish/sim_arguments.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> arguments(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\0') arguments.emplace_back();
    else arguments.back() += static_cast<char>(data[i]);
  }
  std::ostringstream out, err;
  const auto parsed = starfish::cli::parseSimArguments(arguments, out, err);
  if (parsed.exit_code == 0 && !parsed.arguments && out.str().empty()) std::abort();  // neither options nor help
  if (parsed.exit_code == 2 && (parsed.arguments || err.str().empty())) std::abort();  // an error says what
  if (parsed.exit_code != 0 && parsed.exit_code != 2) std::abort();
  return 0;
}
