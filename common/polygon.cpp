#include "common/polygon.hpp"

#include <cmath>
#include <sstream>

#include "common/numbers.hpp"

namespace starfish {

std::optional<std::vector<Point2>> parsePolygon(std::string_view text, std::string& error) {
  std::istringstream in{std::string(text)};
  std::vector<Point2> polygon;
  std::string vertex;
  while (in >> vertex) {
    const auto comma = vertex.find(',');
    double x = 0, y = 0;
    if (comma == std::string::npos || !parseReal(vertex.substr(0, comma), x) ||
        !parseReal(vertex.substr(comma + 1), y) || !std::isfinite(x) || !std::isfinite(y)) {
      error = "bad vertex '" + vertex + "' (expected X,Y)";
      return std::nullopt;
    }
    polygon.push_back({x, y});
  }
  if (polygon.size() < 3) {
    error = "needs at least 3 vertices";
    return std::nullopt;
  }
  return polygon;
}

bool polygonContains(const std::vector<Point2>& polygon, double x, double y) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

}  // namespace starfish
