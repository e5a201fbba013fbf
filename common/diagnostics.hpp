#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace starfish {

// One finding about an input file, printed as `FILE:LINE: message`, or `FILE: message` when it
// concerns the whole file (line 0: it cannot be opened, it is empty, an option names it).
struct Diagnostic {
  enum class Level { Warning, Error };
  std::string file;
  int line = 0;
  std::string message;
  Level level = Level::Error;
  std::string str() const;
};

// A value from the input, quoted for a message: 'text', or its first 40 characters with a count
// when longer, so that a megabyte attribute cannot become a megabyte error line.
std::string quotedValue(std::string_view text);

class Diagnostics {
 public:
  void error(const std::string& file, int line, std::string message);
  void warning(const std::string& file, int line, std::string message);
  bool hasErrors() const;
  // True when an error was added after `mark` (a value of size() taken earlier).
  bool hasErrorsSince(std::size_t mark) const;
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& all() const { return items_; }
  void append(const Diagnostics& other);

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace starfish
