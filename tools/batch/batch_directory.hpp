#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace starfish::batch {

// What a batch directory was made by (DIR/batch.json): a batch is resumed only by the same spec,
// over the same files, with the same build; anything else would mix two batches' cases.
struct Manifest {
  std::string spec;               // the spec file, as given
  std::uint64_t spec_hash = 0;    // BatchSpec::hash
  std::string commit;             // the project's commit the build was made from
  std::uint64_t binary_hash = 0;  // of the starfish executable that runs the cases
  int runs = 0;
  std::uint64_t seed = 0;
};

// Makes DIR (and DIR/cases, DIR/logs) and writes its manifest, or checks the one there against
// `manifest` (its `runs` may differ: --runs extends or shortens a batch); "" or why not, naming
// what differs.
std::string claimDirectory(const std::string& dir, const Manifest& manifest);
std::optional<Manifest> readManifest(const std::string& dir, std::string& error);

// DIR/cases/ID.json, the one record of a finished case.
std::string casePath(const std::string& dir, const std::string& id);
bool caseDone(const std::string& dir, const std::string& id);
// Written to a temporary file and renamed, so that a case file is whole or absent, never cut.
bool writeCaseRecord(const std::string& dir, const std::string& id, const nlohmann::json& record, std::string& error);
// Every case record in DIR/cases, in the order of their index; a file that does not parse is an
// error naming it.
std::vector<nlohmann::json> readCaseRecords(const std::string& dir, std::string& error);
// DIR/runs.jsonl: the records, one per line, rebuilt from the case files (atomically too).
bool writeRunsJsonl(const std::string& dir, const std::vector<nlohmann::json>& records, std::string& error);

std::string hex(std::uint64_t value);

}  // namespace starfish::batch
