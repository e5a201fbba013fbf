#include "common/parameters.hpp"

namespace starfish {

std::string_view nameOf(ParameterSpec::Kind kind) {
  switch (kind) {
    case ParameterSpec::Kind::Real: return "real";
    case ParameterSpec::Kind::Integer: return "integer";
    case ParameterSpec::Kind::Choice: return "choice";
    case ParameterSpec::Kind::Path: return "path";
    case ParameterSpec::Kind::Text: return "text";
  }
  return "unknown";
}

}  // namespace starfish
