<?xml version="1.0"?>
<!-- tests/test_batch.cpp: a batch of the short mission (about 250 s simulated each) in a current
     and sometimes past a cylinder beside the track. -->
<batch runs="6" seed="7" case_timeout_s="300">
  <mission file="../../../missions/bench-short.xml" number="1"/>
  <chart seabed_depth="30"/>
  <current speed_kn="uniform(0,1)" bearing_deg="uniform(0,360)"/>
  <obstacles kind="cylinder" count="int(0,1)" radius_m="uniform(1,2)" height_m="12" offset_m="uniform(20,40)"/>
</batch>
