<?xml version="1.0"?>
<!-- Thesis Fig. 5.2: a loop through seven mission points and back to the start, at 5 m, in a
     2-knot current at 90 degrees; run once with --nav waypoint and once with --nav path. -->
<missions>
  <mission no="1" TimeOut="60">
    <parameters CruisingSpeed="1.6" SafetyDistance="2.5" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="3"/>
    <leg type="STEER" x="250" y="0" z="-5"/>
    <leg type="STEER" x="450" y="150" z="-5"/>
    <leg type="STEER" x="450" y="400" z="-5"/>
    <leg type="STEER" x="250" y="550" z="-5"/>
    <leg type="STEER" x="50" y="550" z="-5"/>
    <leg type="STEER" x="-100" y="400" z="-5"/>
    <leg type="STEER" x="-100" y="150" z="-5"/>
    <leg type="STEER" x="0" y="0" z="0"/>
  </mission>
</missions>
