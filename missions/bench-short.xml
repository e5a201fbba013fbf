<?xml version="1.0"?>
<!-- A short mission for the multi-process benchmark at low warp (bench/multiprocess_bench.cpp):
     the first ~200 m of the default mission's track, dive to 5 m and come back up to 1 m.
     About 250 s of simulated time, so warp 10 takes under half a minute of wall time. -->
<missions>
  <mission no="1" TimeOut="60">
    <parameters CruisingSpeed="1" SafetyDistance="2.5" WaypointRadius="10"
      MaximumDepth="50" MinimumAltitude="1" />
    <leg type="STEER" x="-50" y="120" z="-5" />
    <leg type="STEER" x="-80" y="200" z="-1" />
  </mission>
</missions>
