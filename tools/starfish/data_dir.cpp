#include "data_dir.hpp"

#include <cstdlib>
#include <fstream>
#include <system_error>

namespace starfish::cli {
namespace {

constexpr const char* kMarker = "vehicle/config/starfish.xml";

std::filesystem::path executableDir() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : exe.parent_path();
}

bool hasData(const std::filesystem::path& dir) {
  std::error_code error;
  return !dir.empty() && std::filesystem::is_regular_file(dir / kMarker, error);
}

}  // namespace

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("STARFISH_DATA_DIR"); env != nullptr && *env != '\0') return env;
  const std::filesystem::path exe_dir = executableDir();
  if (exe_dir.empty()) return {};
  const std::filesystem::path installed = (exe_dir / ".." / "share" / "starfish").lexically_normal();
  if (hasData(installed)) return installed;
  std::ifstream build_tree(exe_dir / "starfish-data-dir");
  std::string source_dir;
  if (build_tree && std::getline(build_tree, source_dir) && hasData(source_dir)) return source_dir;
  return {};
}

std::string dataDirSearchDescription() {
  return "$STARFISH_DATA_DIR, <executable's directory>/../share/starfish, then the build tree's source directory";
}

}  // namespace starfish::cli
