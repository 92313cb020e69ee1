# fault.yaml's bus-8 fault with the PSS of st1a_pss.yaml on every machine: the inter-area swing
# that fault.yaml leaves almost undamped dies out within a few cycles.
extends: st1a_pss.yaml
name: kundur_fault_pss

disturbances:
  - {id: F8, type: bus_fault, bus: "8", t_s: 1.0, duration_cycles: 5, r_pu: 0.0, x_pu: 0.0}

simulation:
  t_end: 20
