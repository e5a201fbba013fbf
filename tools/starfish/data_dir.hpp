#pragma once
#include <filesystem>
#include <string>

namespace starfish::cli {

// The directory holding the data `starfish` uses by default (vehicle/config, missions, charts),
// found at run time, never compiled in. The first that applies:
//  1. $STARFISH_DATA_DIR, when set and not empty (taken as given);
//  2. <directory of the executable>/../share/starfish, when it has vehicle/config/starfish.xml
//     (the installed layout: /usr/bin/starfish -> /usr/share/starfish);
//  3. the source tree named in <directory of the executable>/starfish-data-dir, a file CMake writes
//     next to the binary in the build tree only (it is not installed).
// Empty when none applies.
std::filesystem::path dataDir();

// Where dataDir() looked, for error messages.
std::string dataDirSearchDescription();

}  // namespace starfish::cli
