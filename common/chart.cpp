#include "common/chart.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string_view>

#include "common/numbers.hpp"
#include "common/xml_input.hpp"

namespace starfish {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The words of a line, one at a time: a grid row of a big chart is never split into a vector.
class Words {
 public:
  explicit Words(std::string_view text) : rest_(text) {}
  std::optional<std::string_view> next() {
    constexpr std::string_view kBlanks = " \t\r\v\f";
    const auto first = rest_.find_first_not_of(kBlanks);
    if (first == std::string_view::npos) return std::nullopt;
    rest_.remove_prefix(first);
    const auto word = rest_.substr(0, rest_.find_first_of(kBlanks));
    rest_.remove_prefix(word.size());
    return word;
  }
  std::string_view rest() const { return rest_; }

 private:
  std::string_view rest_;
};

// A word of the file as messages quote it: cut to 40 characters, so that a huge one stays readable.
// The header keys of the format (docs/charts.md) and the values each accepts.
enum Key { kDatumLat, kDatumLon, kCell, kRows, kCols, kOriginX, kOriginY, kKeyCount };
struct HeaderKey {
  std::string_view name;
  double low, high;
  const char* unit;
  bool whole;  // a count of cells
};
constexpr HeaderKey kHeaderKeys[kKeyCount] = {
    {"datum_lat", -90, 90, " deg", false},
    {"datum_lon", -180, 180, " deg", false},
    {"cell_m", Chart::kMinCellM, Chart::kMaxCellM, " m", false},
    {"rows", 2, Chart::kMaxSideCells, "", true},
    {"cols", 2, Chart::kMaxSideCells, "", true},
    {"origin_x_m", -Chart::kMaxFrameM, Chart::kMaxFrameM, " m", false},
    {"origin_y_m", -Chart::kMaxFrameM, Chart::kMaxFrameM, " m", false},
};

std::optional<Key> findKey(std::string_view name) {
  for (int k = 0; k < kKeyCount; ++k)
    if (kHeaderKeys[k].name == name) return static_cast<Key>(k);
  return std::nullopt;
}

std::string keyList() {
  std::string list;
  for (const HeaderKey& key : kHeaderKeys) list += (list.empty() ? "" : ", ") + std::string(key.name);
  return list;
}

// Reads a chart's text line by line: the header's keys, forbidden zones and grid rows.
class ChartReader {
 public:
  static constexpr std::size_t kMaxErrors = 20;

  ChartReader(const std::string& file, Diagnostics& out) : file_(file), out_(out), mark_(out.size()) {}

  // False when the rest of the text cannot be read (a bad grid row, or a header the grid cannot follow).
  bool readLine(int line_no, std::string_view line) {
    Words words(line);
    const auto first = words.next();
    if (!first) return true;
    has_text_ = true;
    if ((*first)[0] != '#') return gridRow(line_no, line);
    const std::string_view after_hash = line.substr(line.find('#') + 1);
    Words header(after_hash);
    if (const auto keyword = header.next()) {
      if (*keyword == "forbidden") zone(line_no, header);
      else if (findKey(*keyword)) keys(line_no, Words(after_hash));
      // Any other '#' line ("# source ...") is a comment.
    }
    // Each header line adds at most one error; a file of bad lines is not an unbounded list of them.
    if (out_.size() - mark_ >= kMaxErrors) {
      out_.error(file_, line_no, "stopped after " + std::to_string(kMaxErrors) + " errors; the rest of the chart is not read");
      return false;
    }
    return true;
  }

  std::optional<Chart> finish(int last_line) {
    if (out_.hasErrorsSince(mark_)) return std::nullopt;
    if (row_ == 0) {
      out_.error(file_, 0, has_text_ ? "the chart is empty: no grid rows after its header" : "the chart is empty");
      return std::nullopt;
    }
    if (row_ != rows_) {
      out_.error(file_, last_line, "expected " + std::to_string(rows_) + " grid rows, found " + std::to_string(row_));
      return std::nullopt;
    }
    Chart chart(static_cast<int>(rows_), static_cast<int>(cols_), *values_[kCell], values_[kOriginX].value_or(0),
                values_[kOriginY].value_or(0), std::move(depths_));
    chart.setDatum(values_[kDatumLat].value_or(chart.datumLatitude()),
                   values_[kDatumLon].value_or(chart.datumLongitude()));
    for (auto& zone : zones_) chart.addForbiddenZone(std::move(zone));
    return chart;
  }

 private:
  // The key/value pairs of a header line, up to its first error: after a bad word the pairing of
  // the rest is a guess.
  void keys(int line_no, Words words) {
    if (grid_line_ != 0) {
      out_.error(file_, line_no, "header line after the first grid row (line " + std::to_string(grid_line_) +
                                     "): the header comes first");
      return;
    }
    while (const auto name = words.next()) {
      const auto key = findKey(*name);
      if (!key) {
        out_.error(file_, line_no, "unknown header key " + quotedValue(*name) + " (the keys are " + keyList() + ")");
        return;
      }
      const HeaderKey& spec = kHeaderKeys[*key];
      const auto text = words.next();
      if (!text) {
        out_.error(file_, line_no, "header key '" + std::string(spec.name) + "' has no value");
        return;
      }
      const std::string what = std::string(spec.name) + " " + quotedValue(*text);
      if (values_[*key]) {
        out_.error(file_, line_no, "duplicate header key '" + std::string(spec.name) + "' (first on line " +
                                       std::to_string(key_lines_[*key]) + ")");
        return;
      }
      bool not_finite = false;
      const auto value = parseReal(*text, &not_finite);
      if (!value) {
        out_.error(file_, line_no, what + (not_finite ? " is not a finite number" : " is not a number"));
        return;
      }
      if (!(*value >= spec.low && *value <= spec.high)) {
        // Counts read best whole ("100000"), lengths and angles as the shortest number ("1e+07").
        auto bound = [&spec](double b) { return spec.whole ? std::to_string(static_cast<long>(b)) : formatNumber(b); };
        out_.error(file_, line_no, what + " is outside " + bound(spec.low) + ".." + bound(spec.high) + spec.unit);
        return;
      }
      if (spec.whole && *value != std::floor(*value)) {
        out_.error(file_, line_no, what + " is not a whole number");
        return;
      }
      values_[*key] = *value;
      key_lines_[*key] = line_no;
    }
  }

  void zone(int line_no, Words words) {
    const auto name = words.next();
    if (!name) {
      out_.error(file_, line_no, "forbidden zone without a name (expected '# forbidden NAME X,Y X,Y X,Y ...')");
      return;
    }
    ForbiddenZone zone{std::string(*name), {}};
    const std::string what = "forbidden zone " + quotedValue(*name);
    const std::string_view vertices = words.rest();
    std::size_t count = 0;
    for (Words counting(vertices); counting.next();) ++count;
    if (zone_vertices_ + count > Chart::kMaxZoneVertices) {
      out_.error(file_, line_no, what + " has " + std::to_string(count) + " vertices, more than the " +
                                     std::to_string(Chart::kMaxZoneVertices) + " a chart's zones may have in all" +
                                     (zone_vertices_ > 0 ? " (" + std::to_string(zone_vertices_) + " used by the zones before it)" : ""));
      return;
    }
    zone_vertices_ += count;
    std::string error;
    auto polygon = parsePolygon(vertices, error);
    if (!polygon) {
      out_.error(file_, line_no, what + ": " + error);
      return;
    }
    for (std::size_t i = 0; i < polygon->size(); ++i) {
      const Point2& p = (*polygon)[i];
      if (std::abs(p.x) > Chart::kMaxFrameM || std::abs(p.y) > Chart::kMaxFrameM) {
        out_.error(file_, line_no, what + ": vertex " + std::to_string(i + 1) + " (" + formatNumber(p.x) + "," +
                                       formatNumber(p.y) + ") is outside " + formatNumber(-Chart::kMaxFrameM) + ".." +
                                       formatNumber(Chart::kMaxFrameM) + " m");
        return;
      }
    }
    if (const std::string defect = polygonDefect(*polygon); !defect.empty()) {
      out_.error(file_, line_no, what + " " + defect);
      return;
    }
    for (std::size_t i = 0; i < zones_.size(); ++i)
      if (zones_[i].name == zone.name) {
        out_.error(file_, line_no, "duplicate " + what + " (first on line " + std::to_string(zone_lines_[i]) + ")");
        return;
      }
    zone.polygon = std::move(*polygon);
    zones_.push_back(std::move(zone));
    zone_lines_.push_back(line_no);
  }

  // Whether the header read so far describes a grid within the bounds; says why not.
  bool headerDescribesGrid(int line_no) {
    if (out_.hasErrorsSince(mark_)) return false;  // the header's own errors say what is wrong
    std::string missing;
    int count = 0;
    for (Key key : {kCell, kRows, kCols})
      if (!values_[key]) missing += (count++ ? ", " : "") + std::string(kHeaderKeys[key].name);
    if (count > 0) {
      out_.error(file_, line_no, std::string(count > 1 ? "missing header keys " : "missing header key ") + missing +
                                     " before the first grid row (expected '# cell_m C rows R cols N')");
      return false;
    }
    rows_ = static_cast<long>(*values_[kRows]);  // whole and within kMaxSideCells: checked in keys()
    cols_ = static_cast<long>(*values_[kCols]);
    const int size_line = std::max(key_lines_[kRows], key_lines_[kCols]);
    if (rows_ * cols_ > Chart::kMaxCells) {
      out_.error(file_, size_line,
                 "rows " + std::to_string(rows_) + " x cols " + std::to_string(cols_) + " = " +
                     std::to_string(rows_ * cols_) + " cells, more than the " + std::to_string(Chart::kMaxCells) +
                     " (" + std::to_string(Chart::kMaxCells * sizeof(float) / 1'000'000) + " MB of depths) a chart may have");
      return false;
    }
    // The far edges: the origin is within the frame, so only the last row and column can leave it.
    const double cell = *values_[kCell];
    const double far[2] = {values_[kOriginX].value_or(0) + (rows_ - 1) * cell,
                           values_[kOriginY].value_or(0) + (cols_ - 1) * cell};
    const char* axis[2] = {"x", "y"};
    const char* formula[2] = {"origin_x_m + (rows - 1) * cell_m", "origin_y_m + (cols - 1) * cell_m"};
    for (int i = 0; i < 2; ++i)
      if (far[i] > Chart::kMaxFrameM) {
        const int line = std::max({key_lines_[kCell], i == 0 ? key_lines_[kRows] : key_lines_[kCols],
                                   key_lines_[i == 0 ? kOriginX : kOriginY]});
        out_.error(file_, line, std::string("the grid reaches ") + axis[i] + " = " + formatNumber(far[i]) + " m (" +
                                    formula[i] + "), beyond the local frame's " + formatNumber(Chart::kMaxFrameM) + " m");
        return false;
      }
    return true;
  }

  bool gridRow(int line_no, std::string_view line) {
    if (grid_line_ == 0) {
      grid_line_ = line_no;
      if (!headerDescribesGrid(line_no)) return false;
    }
    if (row_ >= rows_) {
      out_.error(file_, line_no, "more than " + std::to_string(rows_) + " grid rows");
      return false;
    }
    // Room for the grid grows with the rows read, never past the header's size: a header that
    // claims a big grid reserves only what its rows prove.
    const auto total = static_cast<std::size_t>(rows_ * cols_);
    if (depths_.capacity() < depths_.size() + cols_)
      depths_.reserve(std::min(total, std::max(2 * depths_.capacity(), depths_.size() + cols_)));
    long col = 0;
    Words words(line);
    while (const auto word = words.next()) {
      double depth = kNaN;
      if (*word != "nan" && *word != "NaN" &&
          !(parseReal(*word, depth) && depth >= Chart::kMinDepthM && depth <= Chart::kMaxDepthM)) {
        out_.error(file_, line_no, "row " + std::to_string(row_) + " column " + std::to_string(col) + ": bad depth " +
                                       quotedValue(*word) + " (expected " + formatNumber(Chart::kMinDepthM) + ".." +
                                       formatNumber(Chart::kMaxDepthM) + " m or nan)");
        return false;
      }
      if (col < cols_) depths_.push_back(static_cast<float>(depth));
      ++col;
    }
    if (col != cols_) {
      out_.error(file_, line_no, "row " + std::to_string(row_) + " has " + std::to_string(col) + " values, expected " + std::to_string(cols_));
      return false;
    }
    ++row_;
    return true;
  }

  const std::string& file_;
  Diagnostics& out_;
  const std::size_t mark_;
  bool has_text_ = false;
  std::optional<double> values_[kKeyCount];
  int key_lines_[kKeyCount] = {};
  int grid_line_ = 0;  // of the first grid row; 0 before it
  long rows_ = 0, cols_ = 0, row_ = 0;
  std::vector<float> depths_;
  std::vector<ForbiddenZone> zones_;
  std::vector<int> zone_lines_;
  std::size_t zone_vertices_ = 0;
};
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
  const double side = std::ceil(2 * half_extent / cell) + 1;  // NaN for a NaN argument
  if (!(side >= 2 && side <= kMaxSideCells && side * side <= kMaxCells && half_extent <= kMaxFrameM &&
        cell >= kMinCellM && depth >= kMinDepthM && depth <= kMaxDepthM))
    throw std::invalid_argument("Chart::flat: a chart of depth " + formatNumber(depth) + " m, half extent " +
                                formatNumber(half_extent) + " m, cell " + formatNumber(cell) +
                                " m is outside the chart bounds");
  const int n = static_cast<int>(side);
  return Chart(n, n, cell, -half_extent, -half_extent,
               std::vector<float>(static_cast<std::size_t>(n) * n, static_cast<float>(depth)));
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
  if (!(fr >= 0 && fc >= 0 && fr <= rows_ - 1 && fc <= cols_ - 1)) return 0;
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

std::optional<std::pair<double, double>> Chart::rayOverGrid(const double origin[3], const double direction[3],
                                                            double max_range) const {
  double enter = 0, leave = max_range;
  const double start[2] = {(origin[0] - origin_x_) / cell_, (origin[1] - origin_y_) / cell_};
  const double cells_per_metre[2] = {direction[0] / cell_, direction[1] / cell_};
  const double last[2] = {rows_ - 1.0, cols_ - 1.0};
  for (int axis = 0; axis < 2; ++axis) {
    if (cells_per_metre[axis] == 0) {
      if (!(start[axis] >= 0 && start[axis] <= last[axis])) return std::nullopt;
      continue;
    }
    const double low = -start[axis] / cells_per_metre[axis];
    const double high = (last[axis] - start[axis]) / cells_per_metre[axis];
    enter = std::max(enter, std::min(low, high));
    leave = std::min(leave, std::max(low, high));
  }
  if (!(enter <= leave)) return std::nullopt;
  return std::pair{enter, leave};
}

std::optional<double> Chart::raySeabed(const double origin[3], const double direction[3], double max_range,
                                       RayMarch march) const {
  if (!(max_range >= 0)) return std::nullopt;
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(origin[i]) || !std::isfinite(direction[i])) return std::nullopt;
  const auto over_grid = rayOverGrid(origin, direction, max_range);
  if (!over_grid) return std::nullopt;
  // Off the grid all is unknown water: the march starts where the ray comes over the grid and
  // ends where it leaves it, so no ray marches on for ever beside it.
  max_range = over_grid->second;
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
  double s = over_grid->first;
  double previous_s = s;
  double previous_gap = kNaN;  // at previous_s; NaN after a block's exit, where no depth was read
  bool have_previous = false;
  // The last look is at max_range itself, so a crossing between the last step and it is found.
  // Every step is at least min_step, so the looks are bounded; kMaxRayLooks bounds them whatever
  // the ray's length (1 km of ray over 1 m cells at the least step is 2e4 looks).
  for (int look = 0; look < kMaxRayLooks; ++look) {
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
    if (gap <= 0) return have_previous ? refineCrossing(origin, direction, previous_s, previous_gap, s, gap) : s;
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
  return std::nullopt;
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
  auto text = readInputFile(path, out, kMaxFileBytes);
  if (!text) return std::nullopt;
  auto chart = parse(*text, path, out);
  if (chart && !error) {
    const std::lock_guard lock(mutex);
    parsed.insert_or_assign(key, Parsed{written, size, *chart});
  }
  return chart;
}

std::optional<Chart> Chart::parse(const std::string& text, const std::string& file, Diagnostics& out) {
  ChartReader reader(file, out);
  const std::string_view all(text);
  int line_no = 0;
  for (std::size_t start = 0; start < all.size();) {
    const std::size_t end = std::min(all.find('\n', start), all.size());
    if (!reader.readLine(++line_no, all.substr(start, end - start))) return std::nullopt;
    start = end + 1;
  }
  return reader.finish(line_no);
}

}  // namespace starfish
