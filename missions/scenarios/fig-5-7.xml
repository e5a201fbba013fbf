<?xml version="1.0"?>
<!-- Thesis Figs 5.7-5.10: a mission of four mission points at 6 m, aborted by the operator during
     the first leg in each of the four modes (immediate, next point, start, destination). -->
<missions>
  <mission no="1" TimeOut="40">
    <parameters CruisingSpeed="1.5" SafetyDistance="2.5" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="3"/>
    <leg type="STEER" x="400" y="100" z="-6"/>
    <leg type="STEER" x="400" y="400" z="-6"/>
    <leg type="STEER" x="100" y="500" z="-6"/>
    <leg type="STEER" x="-100" y="300" z="-6"/>
  </mission>
</missions>
