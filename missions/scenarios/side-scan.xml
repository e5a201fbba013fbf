<?xml version="1.0"?>
<!-- A side-scan survey leg (docs/payloads.md): dive to 10 m over a 20 m seabed (10 m altitude),
     survey northwards from x=100 to x=400 with the SIDESONARSCAN on, then surface. -->
<missions>
  <mission no="1" TimeOut="30">
    <parameters CruisingSpeed="1.5" SafetyDistance="2.5" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="3"/>
    <leg type="STEER" x="100" y="0" z="-10"/>
    <leg type="STEER" x="400" y="0" z="-10">
      <payload device="SIDESONARSCAN"/>
    </leg>
    <leg type="STEER" x="450" y="0" z="0"/>
  </mission>
</missions>
