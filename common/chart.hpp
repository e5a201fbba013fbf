#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/diagnostics.hpp"
#include "common/polygon.hpp"

namespace starfish {

struct ForbiddenZone {
  std::string name;
  std::vector<Point2> polygon;  // local frame, closed implicitly
  bool contains(double x, double y) const;
};

// A Chart Room map (thesis 3.5.2): a regular grid of seabed depths plus forbidden-zone polygons.
// Row r, column c is at x = origin_x + r*cell, y = origin_y + c*cell; depth positive down, NaN =
// no data (unknown water: never plan or fly through it). File format: docs/charts.md.
class Chart {
 public:
  // What a chart file may hold (docs/robustness.md, Charts). The largest shared survey is 606 x 382
  // cells of 1 m; 1e7 cells (40 MB of depths) hold a 3 km square at 1 m. The local frame spans
  // +-1e7 m, a quarter of the Earth's circumference, beyond which its flat tangent plane is no map.
  static constexpr double kMinCellM = 0.01, kMaxCellM = 10'000;
  static constexpr long kMaxSideCells = 100'000;  // rows or cols
  static constexpr long kMaxCells = 10'000'000;   // rows * cols
  static constexpr double kMaxFrameM = 1e7;       // |x|, |y| of every grid node and zone vertex
  static constexpr double kMinDepthM = -1000, kMaxDepthM = 12'000;
  static constexpr std::size_t kMaxZoneVertices = 10'000;  // all forbidden zones together
  // load's bound on a file: 1e7 cells of "-1000.00 " and their newlines are 91 MB.
  static constexpr std::size_t kMaxFileBytes = 128u << 20;
  // raySeabed's bound on its looks at the chart (steps of at least 1/20 cell each).
  static constexpr int kMaxRayLooks = 1'000'000;

  // Parses a file once per process: a later load of the same unchanged file (same modification
  // time and size) copies the chart parsed the first time.
  static std::optional<Chart> load(const std::string& path, Diagnostics& out);
  static std::optional<Chart> parse(const std::string& text, const std::string& file, Diagnostics& out);
  // A flat seabed of `depth` over a square of side 2*half_extent centred on x = y = 0. Throws
  // std::invalid_argument when the square or the depth is outside the bounds above.
  static Chart flat(double depth, double half_extent = 3000, double cell = 10);
  Chart(int rows, int cols, double cell, double origin_x, double origin_y, std::vector<float> depths);

  // Bilinear depth at (x, y); NaN outside the grid or next to a no-data cell.
  double depthAt(double x, double y) const;
  bool inForbiddenZone(double x, double y) const;
  // How raySeabed marches. Plain: steps bounded by the chart's steepest slope alone, the
  // reference the default is tested against (tests/test_chart_ray.cpp). SkipDeepBlocks: also
  // crosses a block of cells in one step where the ray stays above the block's shallowest seabed.
  enum class RayMarch { SkipDeepBlocks, Plain };
  // First intersection of a ray with the seabed, marching the grid with a step bounded by the
  // chart's steepest slope (no seabed can be skipped). Origin and direction: x north, y east, z up.
  // Unknown cells count as water, and so does all off the grid: the march covers only the part of
  // the ray over the grid. Returns the range in metres, or nullopt within max_range; nullopt too
  // for a non-finite origin or direction, and after kMaxRayLooks looks (a 1 km ray over 1 m cells
  // takes at most 2e4).
  std::optional<double> raySeabed(const double origin[3], const double direction[3], double max_range,
                                  RayMarch march = RayMarch::SkipDeepBlocks) const;

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  double cell() const { return cell_; }
  double originX() const { return origin_x_; }
  double originY() const { return origin_y_; }
  double maxX() const { return origin_x_ + (rows_ - 1) * cell_; }
  double maxY() const { return origin_y_ + (cols_ - 1) * cell_; }
  double datumLatitude() const { return datum_lat_; }
  double datumLongitude() const { return datum_lon_; }
  double deepest() const { return deepest_; }
  float cellDepth(int row, int col) const { return depths_[static_cast<std::size_t>(row) * cols_ + col]; }
  const std::vector<ForbiddenZone>& forbiddenZones() const { return zones_; }
  void addForbiddenZone(ForbiddenZone zone) { zones_.push_back(std::move(zone)); }
  void setDatum(double lat, double lon) { datum_lat_ = lat, datum_lon_ = lon; }

 private:
  // Side of a bounds block in cells: 8 x 8 cells keep the bounds at 1/64 of the grid and still
  // let a ray over a 10 m grid cross 80 m, more than the sonar's range, in one step.
  static constexpr int kBlockCells = 8;

  void computeSlopeBound();
  void computeBlockBounds();
  // depthAt at grid coordinates fr = (x - origin_x) / cell, fc = (y - origin_y) / cell: the march
  // works them out once a look for both the block test and the depth.
  double depthAtGrid(double fr, double fc) const;
  // Metres of ray from grid coordinates (fr, fc) to where it leaves the square of `side` cells
  // whose first row and column are `row` and `col`; the ray crosses cells_per_metre[0] rows and
  // cells_per_metre[1] columns per metre.
  double metresToSquareEdge(double fr, double fc, const double cells_per_metre[2], int row, int col, int side) const;
  // The first seabed crossing between ray parameters `above` (over the seabed) and `below`, given
  // the gaps there; NaN for gap_above when the march did not look at the depth there.
  double refineCrossing(const double origin[3], const double direction[3], double above, double gap_above,
                        double below, double gap_below) const;
  // The part [enter, leave] of the ray up to max_range that is over the grid; nullopt if none.
  std::optional<std::pair<double, double>> rayOverGrid(const double origin[3], const double direction[3],
                                                       double max_range) const;
  // The march's step from grid coordinates (fr, fc), where the depth is unknown: to the next
  // cell; 0 (the least step) off the grid, where only rounding at the grid's edge puts a look.
  double unknownCellStep(double fr, double fc, const double cells_per_metre[2]) const;

  int rows_ = 0, cols_ = 0;
  double cell_ = 1;
  double origin_x_ = 0, origin_y_ = 0;
  double datum_lat_ = 1.3171, datum_lon_ = 103.7482;  // Pandan Reservoir (shared CCL.md default)
  double deepest_ = 0;
  double max_slope_ = 1;  // |d depth / d horizontal| bound for ray marching
  std::vector<float> depths_;
  int block_rows_ = 0, block_cols_ = 0;
  std::vector<double> block_shallowest_;  // least known depth among each block's corner nodes; +inf if none
  std::vector<ForbiddenZone> zones_;
};

}  // namespace starfish
