<?xml version="1.0"?>
<!-- Table 3.1 of the thesis, corrected to be well-formed: mission 2's first leg is now closed
     (<leg .../>). Nothing else changed; see docs/mission-scripts.md. -->
<missions>
  <mission no="1" TimeOut="60">
    <parameters CruisingSpeed="1" SafetyDistance="2.5" WaypointRadius="10"
      MaximumDepth="50" MinimumAltitude="1" />
    <leg type="STEER" x="-399" y="947" z="-5" />
    <leg type="STATIONKEEPING" duration="100" x="-399" y="947" z="-5" />
    <leg type="STEER" x="-52" y="1350" z="-13" >
      <parameter CruisingSpeed="1" />
    </leg>
    <leg type="STEER" x="144" y="1643" z="-10" />
    <leg type="STEER" x="577" y="1724" z="-1" />
  </mission>
  <mission no="2" TimeOut="60">
    <parameters CruisingSpeed="0.7" SafetyDistance="2.5" WaypointRadius="10"
      MaximumDepth="50" MinimumAltitude="4" />
    <leg type="STEER" x="200" y="400" z="-3" />
    <leg type="STEER" x="400" y="600" z="-3" >
      <payload device="SIDESONARSCAN" duration="10"/>
    </leg>
    <leg type="STATIONKEEPING" x="400" y="600" z="-3" />
    <leg type="STEER" x="100" y="100" z="0" />
  </mission>
</missions>
