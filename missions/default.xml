<?xml version="1.0"?>
<!-- The default mission: mission 1 of the thesis's Table 3.1 (its Mission 1, sections 1.2 and 5.7):
     dive from the surface, go through mission points 5-13 m deep with a 100 s station keeping, and
     come back up to 1 m at the end point. Run it on missions/charts/terrain-15m.grid with a current
     (scripts/run-mission.sh does). -->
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
</missions>
