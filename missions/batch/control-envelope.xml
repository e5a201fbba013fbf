<?xml version="1.0"?>
<!-- The control envelope (docs/batch.md, docs/navigation.md): the default mission, the thesis's
     mission 1 over terrain-15m, in a current of 0 to 2.5 knots from every bearing with a slow
     variation, starting on a random heading. No obstacle, no fault. -->
<batch runs="500" seed="2301" case_timeout_s="300">
  <mission file="../default.xml" number="1"/>
  <chart file="../charts/terrain-15m.grid"/>
  <current speed_kn="uniform(0,2.5)" bearing_deg="uniform(0,360)" variation_m_s="uniform(0,0.1)"/>
  <start heading_deg="uniform(0,360)"/>
</batch>
