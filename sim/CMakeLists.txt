# Simulator targets are added by the simulator issue.
