# RECONSTRUCTION: the three-area system of Rai, Gokaraju & Faried, IEEE Trans. Power Delivery
# 28(3), 2013 [R], rebuilt without its one-line diagram (Fig. 5, not available): areas 1, 2 from
# Kundur Example 12.6, area 3 and its tie to bus 7, line charging and load models are our
# choices; see network.yaml for what is reconstructed and why.
# Case A [R] Table II: ~415 MW on 7-9; three-phase-to-ground fault at bus 7 at t = 1 s for
# 3 cycles ([R] V-A), bolted, no line tripped. Loading [R] Table III row A, B, E = network.yaml.
extends: network.yaml
name: three_area_A

disturbances:
  - {id: F7, type: bus_fault, bus: "7", t_s: 1.0, duration_cycles: 3, r_pu: 0.0, x_pu: 0.0}

simulation:
  t_end: 20   # s [R] V-A
