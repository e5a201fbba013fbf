#include "batch_directory.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include <fcntl.h>
#include <unistd.h>

#include "common/diagnostics.hpp"
#include "common/xml_input.hpp"

namespace starfish::batch {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxRecordBytes = 16u << 20;

// Written whole to a temporary file, synced to the disk, then renamed: the file is whole or absent,
// also after the host went down. The temporary is named by this process, as the workers of a
// planned batch write beside each other.
bool writeAtomically(const fs::path& path, const std::string& text, std::string& error) {
  std::string name = ".";
  name += path.filename().string() + "." + std::to_string(getpid()) + ".part";
  const fs::path temporary = path.parent_path() / name;
  const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  std::size_t written = 0;
  while (fd >= 0 && written < text.size()) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n <= 0) break;
    written += static_cast<std::size_t>(n);
  }
  const bool whole = fd >= 0 && written == text.size() && fsync(fd) == 0;
  if (fd >= 0) close(fd);
  std::error_code e;
  if (whole) fs::rename(temporary, path, e);
  if (!whole || e) {
    fs::remove(temporary, e);
    error = path.string() + ": cannot be written";
    return false;
  }
  return true;
}

nlohmann::json toJson(const Manifest& m) {
  return {{"spec", m.spec}, {"spec_hash", hex(m.spec_hash)}, {"commit", m.commit}, {"binary_hash", hex(m.binary_hash)},
          {"runs", m.runs}, {"seed", m.seed}};
}

}  // namespace

std::string hex(std::uint64_t value) {
  char text[24];
  std::snprintf(text, sizeof text, "%016" PRIx64, value);
  return text;
}

std::optional<Manifest> readManifest(const std::string& dir, std::string& error) {
  const std::string path = (fs::path(dir) / "batch.json").string();
  Diagnostics d;
  const auto text = readInputFile(path, d, kMaxRecordBytes);
  if (!text) {
    error = path + ": no batch here (no batch.json)";
    return std::nullopt;
  }
  const auto j = nlohmann::json::parse(*text, nullptr, false);
  if (!j.is_object() || !j.contains("spec_hash") || !j.contains("binary_hash")) {
    error = path + ": not a batch manifest";
    return std::nullopt;
  }
  Manifest m;
  try {
    m.spec = j.value("spec", "");
    m.spec_hash = std::stoull(j.value("spec_hash", "0"), nullptr, 16);
    m.commit = j.value("commit", "");
    m.binary_hash = std::stoull(j.value("binary_hash", "0"), nullptr, 16);
    m.runs = j.value("runs", 0);
    m.seed = j.value("seed", std::uint64_t{0});
  } catch (const std::exception&) {
    error = path + ": not a batch manifest";
    return std::nullopt;
  }
  return m;
}

std::string claimDirectory(const std::string& dir, const Manifest& manifest) {
  std::error_code e;
  for (const char* sub : {"cases", "logs"}) fs::create_directories(fs::path(dir) / sub, e);
  if (e) return dir + ": cannot create the batch directory (" + e.message() + ")";
  if (fs::exists(fs::path(dir) / "batch.json", e)) {
    std::string error;
    const auto there = readManifest(dir, error);
    if (!there) return error;
    if (there->spec_hash != manifest.spec_hash)
      return dir + " holds a batch of another spec, or of the same spec over other files (spec hash " + hex(there->spec_hash) +
             ", this one " + hex(manifest.spec_hash) + "): give another --out";
    if (there->binary_hash != manifest.binary_hash)
      return dir + " was run by another build (commit " + there->commit + ", binary " + hex(there->binary_hash) + "; this is " +
             manifest.commit + ", " + hex(manifest.binary_hash) + "): give another --out";
    if (there->runs == manifest.runs) return "";  // the cases of a planned batch each find it so
  }
  std::string error;
  writeAtomically(fs::path(dir) / "batch.json", toJson(manifest).dump(2) + "\n", error);
  return error;
}

std::string casePath(const std::string& dir, const std::string& id) { return (fs::path(dir) / "cases" / (id + ".json")).string(); }

bool caseDone(const std::string& dir, const std::string& id) {
  std::error_code e;
  return fs::is_regular_file(casePath(dir, id), e);
}

bool writeCaseRecord(const std::string& dir, const std::string& id, const nlohmann::json& record, std::string& error) {
  return writeAtomically(casePath(dir, id), record.dump() + "\n", error);
}

std::vector<nlohmann::json> readCaseRecords(const std::string& dir, std::string& error) {
  std::vector<nlohmann::json> records;
  std::error_code e;
  for (const auto& entry : fs::directory_iterator(fs::path(dir) / "cases", e)) {
    const fs::path& p = entry.path();
    if (p.extension() != ".json" || p.filename().string().starts_with(".")) continue;
    Diagnostics d;
    const auto text = readInputFile(p.string(), d, kMaxRecordBytes);
    auto j = text ? nlohmann::json::parse(*text, nullptr, false) : nlohmann::json();
    // What the report and compare read, each there with its type.
    const bool record = j.is_object() && j.contains("index") && j["index"].is_number_integer() && j.contains("id") && j["id"].is_string() &&
                        j.contains("class") && j["class"].is_string() && j.contains("seed") && j.contains("command") && j["command"].is_string() &&
                        j.contains("parameters") && j["parameters"].is_object() && j.contains("summary") && j.contains("exit");
    if (!record) {
      error = p.string() + ": not a case record";
      return {};
    }
    records.push_back(std::move(j));
  }
  if (e) {
    error = dir + "/cases: cannot be read (" + e.message() + ")";
    return {};
  }
  std::sort(records.begin(), records.end(), [](const auto& a, const auto& b) { return a["index"] < b["index"]; });
  return records;
}

bool writeRunsJsonl(const std::string& dir, const std::vector<nlohmann::json>& records, std::string& error) {
  std::string text;
  for (const auto& r : records) text += r.dump() + "\n";
  return writeAtomically(fs::path(dir) / "runs.jsonl", text, error);
}

}  // namespace starfish::batch
