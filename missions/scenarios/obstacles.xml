<?xml version="1.0"?>
<!-- Figs 5.3-5.4: a straight transit planned on a chart without obstacles, flown through unknown
     ones (tests/scenarios/fig-5-3-depth-mode.args, fig-5-4-altitude-mode.args and
     obstacle-ring-no-way.args put them in the world with --obstacle). Mission 1 goes the default way round (depth mode), mission 2 over
     (altitude mode); --avoidance overrides either. Mission 3 is mission 1 in a corridor 20 m wide
     (OperatingArea): going round an obstacle in it takes the vehicle out (scenario operating-area). -->
<missions>
  <mission no="1" TimeOut="20">
    <parameters CruisingSpeed="1.0" SafetyDistance="5" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="3"/>
    <leg type="STEER" x="20" y="0" z="-20"/>
    <leg type="STEER" x="450" y="0" z="-20"/>
  </mission>
  <mission no="2" TimeOut="20">
    <parameters CruisingSpeed="1.0" SafetyDistance="2" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="2"
                AvoidanceMode="altitude"/>
    <leg type="STEER" x="20" y="0" z="-20"/>
    <leg type="STEER" x="450" y="0" z="-20"/>
  </mission>
  <mission no="3" TimeOut="20">
    <parameters CruisingSpeed="1.0" SafetyDistance="5" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="3"
                OperatingArea="-50,-10 500,-10 500,10 -50,10"/>
    <leg type="STEER" x="20" y="0" z="-20"/>
    <leg type="STEER" x="450" y="0" z="-20"/>
  </mission>
</missions>
