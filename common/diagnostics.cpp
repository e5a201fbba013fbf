#include "common/diagnostics.hpp"

#include <algorithm>

namespace starfish {

// Built by appending: GCC 12 warns falsely (-Wrestrict, its bug 105651) on "literal" + string.
std::string Diagnostic::str() const {
  std::string text = file;
  if (line > 0) text.append(":").append(std::to_string(line));
  text.append(": ");
  if (level == Level::Warning) text.append("warning: ");
  return text.append(message);
}

std::string quotedValue(std::string_view text) {
  constexpr std::size_t kShown = 40;
  std::string quoted(1, '\'');
  quoted.append(text.substr(0, kShown));
  if (text.size() <= kShown) return quoted.append("'");
  return quoted.append("...' (").append(std::to_string(text.size())).append(" characters)");
}

void Diagnostics::error(const std::string& file, int line, std::string message) {
  items_.push_back({file, line, std::move(message), Diagnostic::Level::Error});
}

void Diagnostics::warning(const std::string& file, int line, std::string message) {
  items_.push_back({file, line, std::move(message), Diagnostic::Level::Warning});
}

bool Diagnostics::hasErrors() const {
  return std::any_of(items_.begin(), items_.end(), [](const Diagnostic& d) { return d.level == Diagnostic::Level::Error; });
}

bool Diagnostics::hasErrorsSince(std::size_t mark) const {
  for (std::size_t i = mark; i < items_.size(); ++i)
    if (items_[i].level == Diagnostic::Level::Error) return true;
  return false;
}

void Diagnostics::append(const Diagnostics& other) { items_.insert(items_.end(), other.items_.begin(), other.items_.end()); }

}  // namespace starfish
