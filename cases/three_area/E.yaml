# RECONSTRUCTION: the three-area system of Rai, Gokaraju & Faried, IEEE Trans. Power Delivery
# 28(3), 2013 [R], rebuilt without its one-line diagram (Fig. 5, not available): areas 1, 2 from
# Kundur Example 12.6, area 3 and its tie to bus 7, line charging and load models are our
# choices; see network.yaml for what is reconstructed and why.
# Case E [R] Table II: ~415 MW on 7-9; 300 MW load rejection at bus 9 at t = 1 s ([R] V-A).
# Loading [R] Table III row A, B, E = network.yaml. The rejection drops 300/1800 of LD9
# (1800 + j100): 300 MW and, proportionally, 16.7 Mvar ([R] does not say what happens to Q;
# our choice). Permanent (a rejection has no "3 cycles").
extends: network.yaml
name: three_area_E

disturbances:
  - {id: LR9, type: load_rejection, load: LD9, t_s: 1.0, fraction: 0.16666666666666666}   # 300 / 1800

simulation:
  t_end: 20   # s [R] V-A
