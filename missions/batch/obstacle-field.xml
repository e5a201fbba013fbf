<?xml version="1.0"?>
<!-- The obstacle field (docs/batch.md, docs/obstacles.md): Figs 5.3-5.4's 430 m transit at 20 m
     over a 30 m flat seabed, through uncharted cylinders, walls of piles and rings of pillars the
     chart does not know, most of them on or near the track, in either avoidance mode, in a
     current of 0 to 1 knot from every bearing. -->
<batch runs="500" seed="2302" case_timeout_s="300">
  <mission file="../scenarios/obstacles.xml" number="1"/>
  <chart seabed_depth="30"/>
  <avoidance mode="choice(depth,altitude)"/>
  <current speed_kn="uniform(0,1)" bearing_deg="uniform(0,360)"/>
  <obstacles kind="cylinder" count="int(0,3)" radius_m="uniform(1,5)" height_m="uniform(12,18)" offset_m="normal(0,8)"/>
  <obstacles kind="wall" count="int(0,1)" length_m="uniform(10,40)" thickness_m="2" height_m="uniform(12,16)" angle_deg="uniform(60,120)"
             offset_m="normal(0,10)"/>
  <obstacles kind="ring" count="int(0,1)" ring_radius_m="uniform(25,40)" pillars="int(5,9)" radius_m="uniform(1,2)" height_m="15"/>
  <placement clear_of_start_m="40"/>
</batch>
