#pragma once
#include <optional>
#include <set>
#include <string>

#include <tinyxml2.h>

#include "common/diagnostics.hpp"

namespace starfish {

// Reads a whole input file with a size cap, so a huge or unreadable file is an error, not a stall.
std::optional<std::string> readInputFile(const std::string& path, Diagnostics& out, std::size_t max_bytes = 16u << 20);

// Whether `path` names a regular file; false, never an exception, for any path the system refuses
// (a name too long, a loop of links): std::filesystem's plain queries throw on those.
bool namesRegularFile(const std::string& path);

// Parses XML text; on failure reports the parser's line and message and returns false.
bool parseXml(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& file, Diagnostics& out);

// Attribute readers that report `FILE:LINE: <element> attribute 'name' ...` on bad values.
class XmlElementReader {
 public:
  XmlElementReader(const tinyxml2::XMLElement& element, const std::string& file, Diagnostics& out);
  std::optional<double> number(const char* name, bool required);
  std::optional<long> integer(const char* name, bool required);
  std::optional<std::string> text(const char* name, bool required);
  // An optional non-negative number; clears `ok` when present but bad.
  std::optional<double> optionalNonNegative(const char* name, const char* unit, bool& ok);
  // Warns about every attribute none of the readers above asked for.
  void warnUnknownAttributes();
  // The same as errors, for inputs where an unknown name is a typo, not an extension.
  void refuseUnknownAttributes();
  void error(const std::string& message);
  void warning(const std::string& message);
  int line() const { return element_.GetLineNum(); }
  const char* elementName() const { return element_.Name(); }

 private:
  const char* raw(const char* name, bool required);

  const tinyxml2::XMLElement& element_;
  const std::string& file_;
  Diagnostics& out_;
  std::set<std::string> asked_;
};

}  // namespace starfish
