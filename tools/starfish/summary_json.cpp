#include "summary_json.hpp"

#include <cmath>

namespace starfish::cli {
namespace {

nlohmann::json linkJson(const LinkSummary& link) {
  const auto direction = [](const sim::AcousticModems::Direction& d) {
    return nlohmann::json{{"sent", d.sent}, {"received", d.received}, {"lost", d.lost}};
  };
  const auto seconds = [](const std::optional<double>& t) { return t ? nlohmann::json(*t) : nlohmann::json(nullptr); };
  nlohmann::json commands = nlohmann::json::array();
  for (const auto& c : link.commands)
    commands.push_back({{"id", c.id}, {"command", c.name}, {"outcome", c.outcome}, {"reason", c.reason}, {"sent_s", c.sent_s},
                        {"vehicle_answered_s", seconds(c.acted_s)}, {"operator_heard_s", seconds(c.answered_s)},
                        {"latency_s", c.acted_s ? nlohmann::json(*c.acted_s - c.sent_s) : nlohmann::json(nullptr)},
                        {"sends", c.sends}});
  return {{"to_mothership", direction(link.to_mothership)},
          {"to_vehicle", direction(link.to_vehicle)},
          {"commands", commands},
          {"beacon_heard_s", seconds(link.beacon_heard_s)}};
}

auto optionalJson(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

nlohmann::json trackJson(const sim::TrackScorer& track) {
  nlohmann::json segments = nlohmann::json::array();
  for (const auto& s : track.segments())
    segments.push_back({{"path_revision", s.path_revision}, {"waypoint", s.waypoint}, {"leg", s.leg},
                        {"steering_s", s.steering_s}, {"cross_track_rms_m", s.cross_track_rms_m},
                        {"cross_track_max_m", s.cross_track_max_m},
                        {"bearing_oscillation_pp_deg", optionalJson(s.bearing_oscillation_pp_deg)}});
  nlohmann::json turns = nlohmann::json::array();
  for (const auto& t : track.turns())
    turns.push_back({{"path_revision", t.path_revision}, {"waypoint", t.waypoint}, {"angle_deg", t.angle_deg},
                     {"overshoot_m", t.overshoot_m}});
  return {{"cross_track_rms_m", track.crossTrackRms()},
          {"cross_track_max_m", track.crossTrackMax()},
          {"turn_overshoot_max_m", track.turnOvershootMax()},
          {"bearing_oscillation_pp_deg", optionalJson(track.bearingOscillationMaxDeg())},
          {"segments", segments},
          {"turns", turns}};
}

nlohmann::json safetyActions(const sim::MissionEvaluator& e) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& a : e.safetyActions())
    list.push_back({{"t", a.t},
                    {"action", a.action == safety_action_t::EMERGENCY ? "EMERGENCY" : a.action == safety_action_t::RESTART ? "RESTART" : "ABORT"},
                    {"reason", a.reason}});
  return list;
}

// Each detection with the true target nearest it and the distance between them.
nlohmann::json targetsDetected(const sim::TargetScorer& scorer) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& d : scorer.detections())
    list.push_back({{"t", d.t}, {"sequence", d.sequence}, {"x", d.x}, {"y", d.y}, {"confidence", d.confidence},
                    {"ground_range_m", d.ground_range_m},
                    {"target", d.target < 0 ? nlohmann::json(nullptr) : nlohmann::json(d.target)},
                    {"error_m", d.target < 0 ? nlohmann::json(nullptr) : nlohmann::json(d.error_m)}});
  return list;
}

}  // namespace

nlohmann::json toJson(const HeadlessResult& r) {
  const auto& e = r.evaluation;
  nlohmann::json keeping = nlohmann::json::array();
  for (const auto& k : e.stationKeeping())
    keeping.push_back({{"duration_s", k.duration_s}, {"within_radius_fraction", k.within_radius_fraction},
                       {"depth_error_max_m", k.depth_error_max_m}});
  nlohmann::json altitude_legs = nlohmann::json::array();
  for (const auto& a : e.altitudeLegs())
    altitude_legs.push_back({{"leg", a.leg}, {"altitude_m", a.ordered_m}, {"settled", a.settled},
                             {"min_m", a.settled ? nlohmann::json(a.min_m) : nlohmann::json(nullptr)},
                             {"max_m", a.settled ? nlohmann::json(a.max_m) : nlohmann::json(nullptr)}});
  nlohmann::json events = nlohmann::json::array();
  for (const auto& ev : e.events()) events.push_back({{"t", ev.t}, {"source", ev.source}, {"event", ev.event}});
  nlohmann::json final_position = nullptr;
  if (e.lastTruth())
    final_position = {{"x", e.lastTruth()->position_m[0]}, {"y", e.lastTruth()->position_m[1]}, {"z", e.lastTruth()->position_m[2]}};
  nlohmann::json abort_position = nullptr;
  if (e.abortPosition()) abort_position = {{"x", e.abortPosition()->first}, {"y", e.abortPosition()->second}};
  auto finite = [](double v) { return std::isfinite(v) && std::abs(v) < 1e8 ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json summary = {{"outcome", r.outcome},
                            {"abort_mode", r.abort_mode},
                            {"abort_reason", r.abort_reason},
                            {"abort_cause", r.abort_cause},
                            {"sim_time_s", r.sim_time_s},
                            {"wall_time_s", r.wall_time_s},
                            {"real_time_factor", r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0},
                            {"distance_m", e.distance()},
                            {"waypoints_total", e.waypointsTotal()},
                            {"waypoints_reached", e.waypointsReached()},
                            {"bearing_error_mean_deg", e.bearingErrorMeanDeg()},
                            {"max_turn_per_waypoint_deg", e.maxTurnPerWaypointDeg()},
                            {"collisions", e.collisions()},
                            {"seabed_contacts", e.seabedContacts()},
                            {"energy_wh", e.energyUsedWh()},
                            {"min_clearance_m", finite(e.minClearance())},
                            {"obstacles_detected", e.obstaclesDetected()},
                            {"avoidance_manoeuvres", {{"count", e.avoidanceManoeuvres().depth + e.avoidanceManoeuvres().altitude},
                                                      {"depth", e.avoidanceManoeuvres().depth},
                                                      {"altitude", e.avoidanceManoeuvres().altitude}}},
                            {"replans", e.replans()},
                            {"safety_actions", safetyActions(e)},
                            {"targets_detected", targetsDetected(e.targets())},
                            {"max_depth_m", e.maxDepth()},
                            {"min_altitude_m", finite(e.minAltitude())},
                            {"final_position", final_position},
                            {"abort_position", abort_position},
                            {"station_keeping", keeping},
                            {"altitude_legs", altitude_legs},
                            {"events", events},
                            {"link", linkJson(r.link)},
                            {"log", r.log_file.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.log_file)}};
  summary.update(trackJson(e.track()));
  return summary;
}

}  // namespace starfish::cli
