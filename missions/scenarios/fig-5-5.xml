<?xml version="1.0"?>
<!-- Thesis Figs 5.5-5.6: station keeping for 300 s at the first mission point, then on to the next
     point; mission 2 keeps station until the operator sends CONTINUE. -->
<missions>
  <mission no="1" TimeOut="40">
    <parameters CruisingSpeed="1.5" SafetyDistance="2.5" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="3"/>
    <leg type="STEER" x="200" y="0" z="-8"/>
    <leg type="STATIONKEEPING" duration="300" x="200" y="0" z="-8"/>
    <leg type="STEER" x="200" y="250" z="-8"/>
    <leg type="STEER" x="0" y="250" z="0"/>
  </mission>
  <mission no="2" TimeOut="40">
    <parameters CruisingSpeed="1.5" SafetyDistance="2.5" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="3"/>
    <leg type="STEER" x="200" y="0" z="-8"/>
    <leg type="STATIONKEEPING" x="200" y="0" z="-8"/>
    <leg type="STEER" x="0" y="0" z="0"/>
  </mission>
</missions>
