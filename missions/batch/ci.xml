<?xml version="1.0"?>
<!-- CI's batch (tests/test_batch_runs.cpp): 50 cases of the short mission on fixed seeds, in a
     current of 0 to 2 knots and sometimes past a cylinder near the track; its outcomes are exact,
     so CI checks them against missions/batch/ci-baseline.txt. -->
<batch runs="50" seed="2300" case_timeout_s="300">
  <mission file="../bench-short.xml" number="1"/>
  <chart file="../charts/terrain-15m.grid"/>
  <current speed_kn="uniform(0,2)" bearing_deg="uniform(0,360)"/>
  <obstacles kind="cylinder" count="int(0,1)" radius_m="uniform(1,3)" height_m="uniform(8,14)" offset_m="normal(0,4)"/>
  <placement clear_of_start_m="40"/>
</batch>
