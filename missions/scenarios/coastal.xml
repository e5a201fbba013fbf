<?xml version="1.0"?>
<!-- A transit on the synthetic coastal chart that must be planned: past the shoal at (300, 400)
     and round the marine reserve, at 6 m with 3 m MinimumAltitude, and back on the surface. -->
<missions>
  <mission no="1" TimeOut="60">
    <parameters CruisingSpeed="1.5" SafetyDistance="10" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="3"/>
    <leg type="STEER" x="600" y="600" z="-6"/>
    <leg type="STEER" x="1000" y="0" z="-6"/>
    <leg type="STEER" x="0" y="0" z="0"/>
  </mission>
</missions>
