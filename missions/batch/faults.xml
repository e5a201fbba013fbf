<?xml version="1.0"?>
<!-- Faults during a mission (docs/batch.md, docs/robustness.md "Faults the vehicle survives"):
     the default mission in a 0 to 1 knot current, with one fault of every kind the simulator can
     inject at a random time of the flight. Each should end in its rule's action, never in a
     collision or a seabed contact. -->
<batch runs="500" seed="2303" case_timeout_s="300">
  <mission file="../default.xml" number="1"/>
  <chart file="../charts/terrain-15m.grid"/>
  <current speed_kn="uniform(0,1)" bearing_deg="uniform(0,360)"/>
  <fault kind="choice(leak:nose,leak:tail,stuck:depth,stuck:compass,dropout:dvl,dropout:altimeter,dropout:gps,noisy:depth,thruster,gps_loss,battery_drain,kill:Captain,kill:Path_Executor,kill:Navigator,hang:Path_Executor,hang:Health_Monitor)"
         at_s="uniform(60,1500)" factor="uniform(5,50)" duration_s="choice(0,60,300)"/>
</batch>
