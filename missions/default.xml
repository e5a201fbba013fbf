<?xml version="1.0"?>
<!-- The default mission: the thesis's Mission 1 (section 1.2 and 5.7) - dive at the start point,
     go through mission points at depth, keep station, and surface at the end point. -->
<missions>
  <mission no="1" TimeOut="60">
    <parameters CruisingSpeed="1.5" SafetyDistance="2.5" WaypointRadius="10"
      MaximumDepth="50" MinimumAltitude="3" />
    <leg type="STEER" x="300" y="200" z="-5" />
    <leg type="STATIONKEEPING" duration="60" x="300" y="200" z="-5" />
    <leg type="STEER" x="500" y="600" z="-10" />
    <leg type="STEER" x="200" y="900" z="-8" />
    <leg type="STEER" x="0" y="400" z="0" />
  </mission>
</missions>
