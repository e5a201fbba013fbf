#include "obstacle_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/numbers.hpp"

namespace starfish::batch {
namespace {

struct Point {
  double x, y;
};

// The track the vehicle is to follow: the start, then each leg's point (station keeping repeats one).
std::vector<Point> trackOf(const Mission& mission, const sim::StartPose& start) {
  std::vector<Point> track{{start.x, start.y}};
  for (const Leg& leg : mission.legs)
    if (std::hypot(leg.x - track.back().x, leg.y - track.back().y) > 1e-6) track.push_back({leg.x, leg.y});
  return track;
}

double distanceToSegment(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, length2 = dx * dx + dy * dy;
  const double t = length2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

double distanceToTrack(Point p, const std::vector<Point>& track) {
  double best = std::hypot(p.x - track.front().x, p.y - track.front().y);
  for (std::size_t i = 1; i < track.size(); ++i) best = std::min(best, distanceToSegment(p, track[i - 1], track[i]));
  return best;
}

// A point of the track a fraction `along` (0..1) of its length from the start, and the unit
// direction of the track there.
std::pair<Point, Point> pointAlong(const std::vector<Point>& track, double along) {
  double total = 0;
  for (std::size_t i = 1; i < track.size(); ++i) total += std::hypot(track[i].x - track[i - 1].x, track[i].y - track[i - 1].y);
  double left = along * total;
  for (std::size_t i = 1; i < track.size(); ++i) {
    const double dx = track[i].x - track[i - 1].x, dy = track[i].y - track[i - 1].y, length = std::hypot(dx, dy);
    if (left <= length || i + 1 == track.size()) {
      const double t = length > 0 ? std::min(left / length, 1.0) : 0.0;
      return {{track[i - 1].x + t * dx, track[i - 1].y + t * dy}, {length > 0 ? dx / length : 1, length > 0 ? dy / length : 0}};
    }
    left -= length;
  }
  return {track.front(), {1, 0}};
}

class ObstacleDraws {
 public:
  ObstacleDraws(const BatchSpec& spec, int case_index, std::string prefix)
      : spec_(spec), index_(static_cast<std::uint64_t>(case_index)), prefix_(std::move(prefix)) {}
  double operator()(const std::string& name, const Distribution& d, int decimals = 2) const {
    Stream stream(spec_.seed, index_, prefix_ + name);
    const std::uint64_t a = stream.next(), b = stream.next();
    return *parseReal(formatRounded(std::get<double>(d.sample(a, b)), decimals));
  }
  double unit(const std::string& name) const {
    Stream stream(spec_.seed, index_, prefix_ + name);
    return static_cast<double>(stream.next() >> 11) * 0x1.0p-53;
  }

 private:
  const BatchSpec& spec_;
  std::uint64_t index_;
  std::string prefix_;
};

}  // namespace

ObstacleField placeObstacles(const BatchSpec& spec, const sim::StartPose& start, int case_index) {
  ObstacleField field;
  const std::vector<Point> track = trackOf(spec.mission, start);
  std::vector<Point> waypoints(track.begin() + 1, track.end());
  const double waypoint_radius = spec.mission.defaults.waypoint_radius_m;
  const double clear_of_waypoints = spec.clear_of_waypoints_m.value_or(waypoint_radius + 5);
  int left_out_start = 0, left_out_waypoint = 0;
  for (std::size_t g = 0; g < spec.obstacles.size(); ++g) {
    const ObstacleGroup& group = spec.obstacles[g];
    const std::string name = "obstacles[" + std::to_string(g) + "]";
    const int count = static_cast<int>(ObstacleDraws(spec, case_index, name)(".count", group.count, 0));
    field.counts.push_back(count);
    for (int k = 0; k < count; ++k) {
      const ObstacleDraws draw(spec, case_index, name + "[" + std::to_string(k) + "].");
      const double height = draw("height_m", group.height_m);
      // The cylinders of this obstacle, and the waypoint a ring surrounds (it may stand near it).
      std::vector<sim::Obstacle> parts;
      int ring_waypoint = -1;
      if (group.kind == ObstacleGroup::Kind::Ring && !waypoints.empty()) {
        ring_waypoint = std::min(static_cast<int>(draw.unit("waypoint") * static_cast<double>(waypoints.size())),
                                 static_cast<int>(waypoints.size()) - 1);
        const Point centre = waypoints[static_cast<std::size_t>(ring_waypoint)];
        const double ring = draw("ring_radius_m", group.ring_radius_m), radius = draw("radius_m", group.radius_m);
        const int pillars = std::max(1, static_cast<int>(draw("pillars", group.pillars, 0)));
        const double phase = draw.unit("phase") * 2 * std::numbers::pi;
        for (int p = 0; p < pillars; ++p) {
          const double angle = phase + 2 * std::numbers::pi * p / pillars;
          parts.push_back({centre.x + ring * std::cos(angle), centre.y + ring * std::sin(angle), radius, height});
        }
      } else if (group.kind != ObstacleGroup::Kind::Ring) {
        const auto [on_track, direction] = pointAlong(track, draw.unit("along"));
        const double offset = draw("offset_m", group.offset_m);
        // Offset to port is positive: port of a direction (north, east) is (east, -north).
        const Point centre{on_track.x + direction.y * offset, on_track.y - direction.x * offset};
        if (group.kind == ObstacleGroup::Kind::Cylinder) {
          parts.push_back({centre.x, centre.y, draw("radius_m", group.radius_m), height});
        } else {
          // A wall: touching piles `thickness` across, turned `angle` from the track (90: across it).
          const double length = draw("length_m", group.length_m), thickness = draw("thickness_m", group.thickness_m);
          const double angle = std::atan2(direction.y, direction.x) + draw("angle_deg", group.angle_deg, 1) * std::numbers::pi / 180;
          const int piles = std::max(2, static_cast<int>(std::ceil(length / (0.75 * thickness))) + 1);
          for (int p = 0; p < piles; ++p) {
            const double s = -length / 2 + length * p / (piles - 1);
            parts.push_back({centre.x + s * std::cos(angle), centre.y + s * std::sin(angle), thickness / 2, height});
          }
        }
      }
      for (sim::Obstacle o : parts) {
        // To the centimetre, as its argument is written: the obstacle judged is the one flown.
        o.x = *parseReal(formatRounded(o.x, 2));
        o.y = *parseReal(formatRounded(o.y, 2));
        const Point at{o.x, o.y};
        if (std::hypot(at.x - start.x, at.y - start.y) < spec.clear_of_start_m + o.radius) {
          ++left_out_start;
          continue;
        }
        bool near_waypoint = false;
        for (std::size_t w = 0; w < waypoints.size(); ++w)
          near_waypoint = near_waypoint || (static_cast<int>(w) != ring_waypoint &&
                                            std::hypot(at.x - waypoints[w].x, at.y - waypoints[w].y) < clear_of_waypoints + o.radius);
        if (near_waypoint) {
          ++left_out_waypoint;
          continue;
        }
        if (distanceToTrack(at, track) - o.radius <= spec.mission.defaults.safety_distance_m) ++field.within_safety_distance;
        field.obstacles.push_back(o);
      }
    }
  }
  if (left_out_start > 0)
    field.notes.push_back(std::to_string(left_out_start) + " cylinder(s) left out within " + formatNumber(spec.clear_of_start_m) +
                          " m of the start");
  if (left_out_waypoint > 0)
    field.notes.push_back(std::to_string(left_out_waypoint) + " cylinder(s) left out within " + formatNumber(clear_of_waypoints) +
                          " m of a waypoint");
  return field;
}

}  // namespace starfish::batch
