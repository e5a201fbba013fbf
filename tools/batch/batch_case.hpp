#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch_spec.hpp"

namespace starfish::batch {

// One case of a batch: what the spec's distributions gave it, and the `starfish sim` arguments
// that fly it. A case depends on nothing but the spec and its index, so a batch resumed, split
// over machines or run again gives every case the same values (docs/batch.md).
struct BatchCase {
  int index = 0;
  std::string id;          // "c000042": the name of its files
  std::uint64_t seed = 0;  // starfish sim --seed
  // Parameter name -> the value the case used (a number or a word), as rounded in the arguments.
  nlohmann::json parameters = nlohmann::json::object();
  std::vector<std::string> sim_arguments;  // what follows `starfish sim`; --json included
  std::vector<std::string> notes;          // what the generator left out, and why
};

BatchCase makeCase(const BatchSpec& spec, int index);
std::string caseId(int index);

// `starfish sim ARGUMENTS...` for a shell, every word quoted where it needs to be.
std::string commandLine(const std::string& binary, const std::vector<std::string>& sim_arguments);

}  // namespace starfish::batch
