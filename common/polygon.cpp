#include "common/polygon.hpp"

#include <cmath>
#include <sstream>

#include "common/diagnostics.hpp"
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
      error = "bad vertex " + quotedValue(vertex) + " (expected X,Y)";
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

namespace {
double cross(const Point2& o, const Point2& a, const Point2& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }
// Proper crossing of segments ab and cd (touching at an end is not one).
bool crosses(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}
}  // namespace

std::string polygonDefect(const std::vector<Point2>& polygon) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (crosses(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n]))
        return "has crossing edges (" + std::to_string(i + 1) + " and " + std::to_string(j + 1) + ")";
    }
  double twice_area = 0;
  for (std::size_t i = 0; i < n; ++i) twice_area += cross({0, 0}, polygon[i], polygon[(i + 1) % n]);
  if (std::abs(twice_area) < 1e-6) return "encloses no area";
  return "";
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
