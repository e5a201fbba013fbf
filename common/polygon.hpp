#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace starfish {

struct Point2 {
  double x = 0;  // north, metres
  double y = 0;  // east, metres
};

// A closed polygon in the local frame (forbidden zones, the operating area): vertices "X,Y X,Y ..."
// separated by white space, at least three, all finite; else nullopt and why.
std::optional<std::vector<Point2>> parsePolygon(std::string_view text, std::string& error);
// Why the polygon cannot bound an area (it encloses none, or two of its edges cross), or "".
std::string polygonDefect(const std::vector<Point2>& polygon);
// Even-odd rule; a point on an edge may fall either way.
bool polygonContains(const std::vector<Point2>& polygon, double x, double y);

}  // namespace starfish
