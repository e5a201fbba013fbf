<?xml version="1.0"?>
<!-- Missions that must be refused or abandoned: mission 1's target lies in the coastal chart's
     marine reserve (a forbidden zone); mission 2 heads north, into whatever current is given. -->
<missions>
  <mission no="1" TimeOut="30">
    <parameters CruisingSpeed="1.5" SafetyDistance="2.5" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="3"/>
    <leg type="STEER" x="650" y="0" z="-5"/>
    <leg type="STEER" x="0" y="0" z="0"/>
  </mission>
  <mission no="2" TimeOut="30">
    <parameters CruisingSpeed="1.5" SafetyDistance="2.5" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="3"/>
    <leg type="STEER" x="600" y="0" z="-5"/>
  </mission>
</missions>
