<?xml version="1.0"?>
<!-- The chart the vehicle knows is not the sea, over a real survey (issue 9): 260 m west at 11 m
     across the Portsmouth Harbor chart, planned on a flat 20 m seabed (--seabed-depth 20) and flown
     over ../shared/data/charts/portsmouth_sh2007_1m.grid (--world-chart; not shipped), whose west
     side shoals from 14 m to 10.3 m on this line, above the path. Mission 1 avoids in depth mode,
     mission 2 in altitude mode. -->
<missions>
  <mission no="1" TimeOut="20">
    <parameters CruisingSpeed="1.0" SafetyDistance="2" WaypointRadius="5" MaximumDepth="50" MinimumAltitude="1"/>
    <leg type="STEER" x="300" y="330" z="-11"/>
    <leg type="STEER" x="300" y="70" z="-11"/>
    <leg type="STEER" x="300" y="60" z="0"/>
  </mission>
  <mission no="2" TimeOut="20">
    <parameters CruisingSpeed="1.0" SafetyDistance="2" WaypointRadius="5" MaximumDepth="50" MinimumAltitude="1"
                AvoidanceMode="altitude"/>
    <leg type="STEER" x="300" y="330" z="-11"/>
    <leg type="STEER" x="300" y="70" z="-11"/>
    <leg type="STEER" x="300" y="60" z="0"/>
  </mission>
</missions>
