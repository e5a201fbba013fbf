<?xml version="1.0"?>
<missions>
  <mission no="7" TimeOut="30">
    <parameters CruisingSpeed="1.2" SafetyDistance="3" WaypointRadius="8" MaximumDepth="20" MinimumAltitude="2"/>
    <leg type="STEER" x="10" y="20" z="-4">
      <parameter WaypointRadius="5" MaximumDepth="30"/>
      <payload device="SIDESCAN"/>
      <payload device="CTD" duration="12.5"/>
    </leg>
    <leg type="STATIONKEEPING" x="10" y="20" z="-4" duration="0"/>
    <leg type="STEER" x="0" y="0" z="0"/>
  </mission>
</missions>
