#include "common/chart.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>

#include "common/numbers.hpp"
#include "common/xml_input.hpp"

namespace starfish {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// "key value key value" pairs of a `#` header line.
std::vector<std::pair<std::string, std::string>> headerPairs(const std::string& line) {
  std::istringstream in(line.substr(1));
  std::vector<std::pair<std::string, std::string>> pairs;
  std::string key, value;
  while (in >> key >> value) pairs.emplace_back(key, value);
  return pairs;
}

std::optional<ForbiddenZone> parseZone(const std::string& line, const std::string& file, int line_no, Diagnostics& out) {
  std::istringstream in(line.substr(1));
  std::string keyword;
  ForbiddenZone zone;
  in >> keyword >> zone.name;
  std::string vertices, error;
  std::getline(in, vertices);
  auto polygon = parsePolygon(vertices, error);
  if (!polygon) {
    out.error(file, line_no, "forbidden zone '" + zone.name + "': " + error);
    return std::nullopt;
  }
  zone.polygon = std::move(*polygon);
  return zone;
}

}  // namespace

bool ForbiddenZone::contains(double x, double y) const { return polygonContains(polygon, x, y); }

Chart::Chart(int rows, int cols, double cell, double origin_x, double origin_y, std::vector<float> depths)
    : rows_(rows), cols_(cols), cell_(cell), origin_x_(origin_x), origin_y_(origin_y), depths_(std::move(depths)) {
  for (float d : depths_)
    if (std::isfinite(d)) deepest_ = std::max(deepest_, static_cast<double>(d));
  computeSlopeBound();
  computeBlockBounds();
}

Chart Chart::flat(double depth, double half_extent, double cell) {
  const int n = static_cast<int>(std::ceil(2 * half_extent / cell)) + 1;
  Chart chart(n, n, cell, -half_extent, -half_extent,
              std::vector<float>(static_cast<std::size_t>(n) * n, static_cast<float>(depth)));
  return chart;
}

void Chart::computeSlopeBound() {
  double steepest = 0;
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const double d = cellDepth(r, c);
      if (!std::isfinite(d)) continue;
      if (r + 1 < rows_ && std::isfinite(cellDepth(r + 1, c))) steepest = std::max(steepest, std::abs(cellDepth(r + 1, c) - d));
      if (c + 1 < cols_ && std::isfinite(cellDepth(r, c + 1))) steepest = std::max(steepest, std::abs(cellDepth(r, c + 1) - d));
    }
  }
  // Bilinear interpolation is Lipschitz with at most sqrt(2) times the steepest cell-edge slope.
  max_slope_ = std::sqrt(2.0) * steepest / cell_ + 1e-6;
}

void Chart::computeBlockBounds() {
  block_rows_ = std::max(1, (rows_ - 1 + kBlockCells - 1) / kBlockCells);
  block_cols_ = std::max(1, (cols_ - 1 + kBlockCells - 1) / kBlockCells);
  block_shallowest_.assign(static_cast<std::size_t>(block_rows_) * block_cols_, kInfinity);
  // A node on a block edge is a corner of the cells on both sides, so it counts in both blocks.
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const double d = cellDepth(r, c);
      if (!std::isfinite(d)) continue;
      for (int br = std::max(0, (r - 1) / kBlockCells); br <= std::min(r / kBlockCells, block_rows_ - 1); ++br)
        for (int bc = std::max(0, (c - 1) / kBlockCells); bc <= std::min(c / kBlockCells, block_cols_ - 1); ++bc) {
          double& shallowest = block_shallowest_[static_cast<std::size_t>(br) * block_cols_ + bc];
          shallowest = std::min(shallowest, d);
        }
    }
  }
}

double Chart::depthAt(double x, double y) const { return depthAtGrid((x - origin_x_) / cell_, (y - origin_y_) / cell_); }

double Chart::depthAtGrid(double fr, double fc) const {
  if (!(fr >= 0 && fc >= 0 && fr <= rows_ - 1 && fc <= cols_ - 1)) return kNaN;
  const int r = std::min(static_cast<int>(fr), rows_ - 2 < 0 ? 0 : rows_ - 2);
  const int c = std::min(static_cast<int>(fc), cols_ - 2 < 0 ? 0 : cols_ - 2);
  const double tr = fr - r, tc = fc - c;
  const int r1 = std::min(r + 1, rows_ - 1), c1 = std::min(c + 1, cols_ - 1);
  // Corners with zero weight do not count, so a point on a known cell's edge stays known.
  const double weights[4] = {(1 - tr) * (1 - tc), (1 - tr) * tc, tr * (1 - tc), tr * tc};
  const double corners[4] = {cellDepth(r, c), cellDepth(r, c1), cellDepth(r1, c), cellDepth(r1, c1)};
  double depth = 0;
  for (int i = 0; i < 4; ++i) {
    if (weights[i] <= 0) continue;
    if (!std::isfinite(corners[i])) return kNaN;
    depth += weights[i] * corners[i];
  }
  return depth;
}

bool Chart::inForbiddenZone(double x, double y) const {
  return std::any_of(zones_.begin(), zones_.end(), [&](const ForbiddenZone& z) { return z.contains(x, y); });
}

double Chart::metresToSquareEdge(double fr, double fc, const double cells_per_metre[2], int row, int col,
                                 int side) const {
  // Along one grid axis: from f (cells) to the edge of [low, low + side] the ray heads for.
  auto toEdge = [side](double f, double cells_per_metre, int low) {
    if (cells_per_metre > 0) return (low + side - f) / cells_per_metre;
    if (cells_per_metre < 0) return (low - f) / cells_per_metre;
    return kInfinity;
  };
  return std::min(toEdge(fr, cells_per_metre[0], row), toEdge(fc, cells_per_metre[1], col));
}

double Chart::unknownCellStep(double fr, double fc, const double cells_per_metre[2]) const {
  if (!(fr >= 0 && fc >= 0 && fr <= rows_ - 1 && fc <= cols_ - 1)) return cell_;
  // Inside a cell with a no-data corner all is water, but the next cell may be known: stop there.
  const int r = std::min(static_cast<int>(fr), rows_ - 2), c = std::min(static_cast<int>(fc), cols_ - 2);
  return metresToSquareEdge(fr, fc, cells_per_metre, r, c, 1) + 1e-6 * cell_;
}

double Chart::refineCrossing(const double origin[3], const double direction[3], double above, double gap_above,
                             double below, double gap_below) const {
  auto gapAt = [&](double s) {
    const double d = depthAt(origin[0] + direction[0] * s, origin[1] + direction[1] * s);
    return std::isfinite(d) ? origin[2] + direction[2] * s + d : kInfinity;
  };
  // The Illinois variant of false position: the gap is smooth inside a cell, so interpolating it
  // converges in a few looks where bisection took 20; halving the weight of an end that keeps
  // its place stops one end from sticking. It keeps a bracket like bisection: gap > 0 at `above`.
  constexpr double kResolutionM = 1e-5;
  if (std::isnan(gap_above)) gap_above = gapAt(above);
  int kept = 0;  // +1: `above` moved last, -1: `below` moved last
  for (int i = 0; i < 60 && below - above > kResolutionM; ++i) {
    double s = std::isfinite(gap_above) ? (above * gap_below - below * gap_above) / (gap_below - gap_above) : kNaN;
    if (!(s > above && s < below)) s = 0.5 * (above + below);
    const double gap = gapAt(s);
    if (gap <= 0) {
      below = s, gap_below = gap;
      if (kept == -1) gap_above *= 0.5;
      kept = -1;
    } else {
      above = s, gap_above = gap;
      if (kept == 1) gap_below *= 0.5;
      kept = 1;
    }
  }
  return below;
}

std::optional<double> Chart::raySeabed(const double origin[3], const double direction[3], double max_range,
                                       RayMarch march) const {
  if (!(max_range >= 0)) return std::nullopt;
  const double cells_per_metre[2] = {direction[0] / cell_, direction[1] / cell_};
  // The gap can close at most at rate (descent rate + slope * horizontal rate) per metre of ray.
  // Worked out at the first look that steps by the gap: most rays cross only deep blocks.
  double closing = kNaN;
  const double min_step = 0.05 * cell_;
  // The block a descending ray was last found possibly to meet the seabed in. Its lowest point in
  // a block is where it leaves it, the same from every look, so while it is in that block every
  // look would find the same; the test is skipped only when its clearance was 0 or less, so that
  // the rounding of a look's exit point could not have tipped the comparison.
  int seabed_block = -1;
  double s = 0;
  double previous_s = 0;
  double previous_gap = kNaN;  // at previous_s; NaN after a block's exit, where no depth was read
  bool have_previous = false;
  // The last look is at max_range itself, so a crossing between the last step and it is found.
  while (true) {
    const double px = origin[0] + direction[0] * s, py = origin[1] + direction[1] * s, pz = origin[2] + direction[2] * s;
    const double fr = (px - origin_x_) / cell_, fc = (py - origin_y_) / cell_;
    const bool on_grid = fr >= 0 && fc >= 0 && fr <= rows_ - 1 && fc <= cols_ - 1;
    if (march == RayMarch::SkipDeepBlocks && on_grid) {
      const int br = std::min(static_cast<int>(fr) / kBlockCells, block_rows_ - 1);
      const int bc = std::min(static_cast<int>(fc) / kBlockCells, block_cols_ - 1);
      const int block = br * block_cols_ + bc;
      if (block != seabed_block) {
        const double exit =
            s + metresToSquareEdge(fr, fc, cells_per_metre, br * kBlockCells, bc * kBlockCells, kBlockCells);
        const double lowest_z = direction[2] < 0 ? origin[2] + direction[2] * exit : pz;
        // Bilinear depths are weighted means of the corners, so none is shallower than the
        // shallowest corner; the margin absorbs the rounding of those means.
        constexpr double kRoundingMarginM = 1e-6;
        const double clearance = lowest_z + block_shallowest_[static_cast<std::size_t>(block)];
        if (clearance > kRoundingMarginM) {
          if (exit >= max_range) return std::nullopt;
          // The block's edge is clear too; the nudge past it lands the next look in the next block.
          previous_s = exit;
          previous_gap = kNaN;
          have_previous = true;
          s = std::min(exit + 1e-6 * cell_, max_range);
          continue;
        }
        if (direction[2] < 0 && clearance <= 0) seabed_block = block;
      }
    }
    const double depth = on_grid ? depthAtGrid(fr, fc) : kNaN;
    const double gap = std::isfinite(depth) ? pz + depth : kInfinity;  // height above seabed
    if (gap <= 0) return have_previous ? refineCrossing(origin, direction, previous_s, previous_gap, s, gap) : 0.0;
    if (s >= max_range) return std::nullopt;
    previous_s = s;
    previous_gap = gap;
    have_previous = true;
    double step;
    if (std::isfinite(gap)) {
      if (std::isnan(closing)) closing = std::max(0.0, -direction[2]) + max_slope_ * std::hypot(direction[0], direction[1]);
      step = closing > 1e-9 ? gap / closing : max_range;
    } else {
      step = unknownCellStep(fr, fc, cells_per_metre);
    }
    s = std::min(s + std::max(step, min_step), max_range);
  }
}

std::optional<Chart> Chart::load(const std::string& path, Diagnostics& out) {
  // The simulator and the planner of one run load the same chart; parsing the text is nearly all
  // of a load, so a process parses each version of a file once (a copy is a memcpy of the grid).
  struct Parsed {
    std::filesystem::file_time_type written;
    std::uintmax_t size;
    Chart chart;
  };
  static std::mutex mutex;
  static std::map<std::string, Parsed> parsed;
  std::error_code error;
  const std::string key = std::filesystem::weakly_canonical(path, error).string();
  const auto written = std::filesystem::last_write_time(path, error);
  const auto size = error ? 0 : std::filesystem::file_size(path, error);
  if (!error) {
    const std::lock_guard lock(mutex);
    if (auto it = parsed.find(key); it != parsed.end() && it->second.written == written && it->second.size == size)
      return it->second.chart;
  }
  auto text = readInputFile(path, out, 256u << 20);
  if (!text) return std::nullopt;
  auto chart = parse(*text, path, out);
  if (chart && !error) {
    const std::lock_guard lock(mutex);
    parsed.insert_or_assign(key, Parsed{written, size, *chart});
  }
  return chart;
}

std::optional<Chart> Chart::parse(const std::string& text, const std::string& file, Diagnostics& out) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  double lat = 1.3171, lon = 103.7482, cell = 0, origin_x = 0, origin_y = 0;
  long rows = 0, cols = 0;
  std::vector<ForbiddenZone> zones;
  std::vector<float> depths;
  long row = 0;
  bool ok = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.rfind("# source", 0) == 0 || line.rfind("#source", 0) == 0) continue;  // free text
      if (line.find("forbidden") != std::string::npos && line.find("forbidden") < 4) {
        if (auto zone = parseZone(line, file, line_no, out)) zones.push_back(*zone);
        else ok = false;
        continue;
      }
      for (const auto& [key, value] : headerPairs(line)) {
        double v = 0;
        if (!parseReal(value, v) || !std::isfinite(v)) continue;
        if (key == "datum_lat") lat = v;
        else if (key == "datum_lon") lon = v;
        else if (key == "cell_m") cell = v;
        else if (key == "rows") rows = static_cast<long>(v);
        else if (key == "cols") cols = static_cast<long>(v);
        else if (key == "origin_x_m") origin_x = v;
        else if (key == "origin_y_m") origin_y = v;
      }
      continue;
    }
    if (cell <= 0 || rows <= 1 || cols <= 1 || rows * cols > 50'000'000) {
      out.error(file, line_no, "grid data before a valid '# cell_m C rows R cols N' header");
      return std::nullopt;
    }
    if (depths.empty()) depths.reserve(static_cast<std::size_t>(rows * cols));
    if (row >= rows) {
      out.error(file, line_no, "more than " + std::to_string(rows) + " grid rows");
      return std::nullopt;
    }
    std::istringstream values(line);
    std::string token;
    long col = 0;
    while (values >> token) {
      double d = kNaN;
      if (token != "nan" && token != "NaN" && (!parseReal(token, d) || !std::isfinite(d) || d < -1000 || d > 12000)) {
        out.error(file, line_no, "row " + std::to_string(row) + " column " + std::to_string(col) + ": bad depth '" + token + "'");
        return std::nullopt;
      }
      if (col < cols) depths.push_back(static_cast<float>(d));
      ++col;
    }
    if (col != cols) {
      out.error(file, line_no, "row " + std::to_string(row) + " has " + std::to_string(col) + " values, expected " + std::to_string(cols));
      return std::nullopt;
    }
    ++row;
  }
  if (row != rows || rows == 0) {
    out.error(file, line_no, "expected " + std::to_string(rows) + " grid rows, found " + std::to_string(row));
    return std::nullopt;
  }
  if (!ok) return std::nullopt;
  Chart chart(static_cast<int>(rows), static_cast<int>(cols), cell, origin_x, origin_y, std::move(depths));
  chart.setDatum(lat, lon);
  for (auto& zone : zones) chart.addForbiddenZone(std::move(zone));
  return chart;
}

}  // namespace starfish
