#include "common/xml_input.hpp"

#include "common/numbers.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace starfish {
namespace {

std::string trimmed(const char* value) {
  std::string text(value);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

}  // namespace

std::optional<std::string> readInputFile(const std::string& path, Diagnostics& out, std::size_t max_bytes) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    out.error(path, 0, "is a directory, not a file");
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    out.error(path, 0, "cannot open file");
    return std::nullopt;
  }
  // Read, never trust a size: a device or a pipe (/dev/zero) has none and may not end, so the cap
  // counts the bytes read.
  std::string text;
  std::array<char, 1 << 16> chunk{};
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      out.error(path, 0, "file is larger than " + std::to_string(max_bytes >> 20) + " MiB");
      return std::nullopt;
    }
  }
  return text;
}

bool namesRegularFile(const std::string& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}

bool parseXml(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& file, Diagnostics& out) {
  if (text.find('\0') != std::string::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find('\0')), '\n');
    out.error(file, static_cast<int>(line), "not an XML text file (NUL byte)");
    return false;
  }
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    std::string detail = doc.ErrorStr() ? doc.ErrorStr() : "";
    // tinyxml2 prefixes "Error=XML_ERROR_... ErrorID=N (0xN) Line number=N: "; keep the useful tail.
    if (auto colon = detail.find(": "); colon != std::string::npos) detail = detail.substr(colon + 2);
    std::string message;
    switch (doc.ErrorID()) {
      case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
        message = "an element is not closed before its parent ends (" + detail + ")";
        break;
      case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: message = "the document is empty"; break;
      case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: message = "bad attribute syntax (" + detail + ")"; break;
      default: message = std::string(doc.ErrorName()) + (detail.empty() ? "" : " (" + detail + ")");
    }
    out.error(file, std::max(doc.ErrorLineNum(), 1), "not well-formed XML: " + message);
    return false;
  }
  return true;
}

XmlElementReader::XmlElementReader(const tinyxml2::XMLElement& element, const std::string& file, Diagnostics& out)
    : element_(element), file_(file), out_(out) {}

const char* XmlElementReader::raw(const char* name, bool required) {
  asked_.insert(name);
  const char* value = element_.Attribute(name);
  if (value == nullptr && required) error(std::string("missing attribute '") + name + "'");
  return value;
}

std::optional<double> XmlElementReader::number(const char* name, bool required) {
  const char* value = raw(name, required);
  if (value == nullptr) return std::nullopt;
  bool not_finite = false;
  const auto parsed = parseReal(value, &not_finite);
  if (!parsed)
    error(std::string("attribute '") + name + (not_finite ? "' is not a finite number: " : "' is not a number: ") +
          quotedValue(value));
  return parsed;
}

std::optional<long> XmlElementReader::integer(const char* name, bool required) {
  const char* value = raw(name, required);
  if (value == nullptr) return std::nullopt;
  const auto parsed = parseInteger(value);
  if (!parsed) error(std::string("attribute '") + name + "' is not an integer: " + quotedValue(value));
  return parsed;
}

std::optional<std::string> XmlElementReader::text(const char* name, bool required) {
  const char* value = raw(name, required);
  if (value == nullptr) return std::nullopt;
  return trimmed(value);
}

std::optional<double> XmlElementReader::optionalNonNegative(const char* name, const char* unit, bool& ok) {
  if (element_.Attribute(name) == nullptr) {
    asked_.insert(name);
    return std::nullopt;
  }
  auto value = number(name, false);
  if (value && *value < 0) {
    error(std::string("attribute '") + name + "' must be non-negative " + unit);
    value.reset();
  }
  ok = ok && value.has_value();
  return value;
}

void XmlElementReader::warnUnknownAttributes() {
  for (const tinyxml2::XMLAttribute* a = element_.FirstAttribute(); a != nullptr; a = a->Next())
    if (!asked_.contains(a->Name())) warning(std::string("unknown attribute '") + a->Name() + "' ignored");
}

void XmlElementReader::refuseUnknownAttributes() {
  for (const tinyxml2::XMLAttribute* a = element_.FirstAttribute(); a != nullptr; a = a->Next())
    if (!asked_.contains(a->Name())) error(std::string("unknown attribute '") + a->Name() + "'");
}

void XmlElementReader::error(const std::string& message) {
  out_.error(file_, line(), std::string("<") + element_.Name() + ">: " + message);
}

void XmlElementReader::warning(const std::string& message) {
  out_.warning(file_, line(), std::string("<") + element_.Name() + ">: " + message);
}

}  // namespace starfish
