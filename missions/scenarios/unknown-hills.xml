<?xml version="1.0"?>
<!-- The chart the vehicle knows is not the sea (issue 9): 1.8 km east at 13.5 m, planned on a flat
     20 m seabed (--seabed-depth 20) and flown over missions/charts/terrain-15m.grid
     (--world-chart), whose hills rise to 12.7 m on this line, above the path.
     Mission 1 avoids in depth mode, mission 2 in altitude mode. -->
<missions>
  <mission no="1" TimeOut="45">
    <parameters CruisingSpeed="1.5" SafetyDistance="3" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="3"/>
    <leg type="STEER" x="240" y="20" z="-13.5"/>
    <leg type="STEER" x="240" y="1800" z="-13.5"/>
  </mission>
  <mission no="2" TimeOut="45">
    <parameters CruisingSpeed="1.5" SafetyDistance="3" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="3"
                AvoidanceMode="altitude"/>
    <leg type="STEER" x="240" y="20" z="-13.5"/>
    <leg type="STEER" x="240" y="1800" z="-13.5"/>
  </mission>
</missions>
