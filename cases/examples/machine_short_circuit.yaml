# Sudden three-phase short circuit at the terminals of an unloaded synchronous machine at rated
# voltage (Kundur 1994 §3.7.3; IEEE Std 115-2019, the sudden short-circuit test), EMT: the phase
# currents gen.G1.ia_pu, ib_pu, ic_pu (pu of the rated peak phase current) carry the AC envelope
# of X''d, X'd, Xd with T''d, T'd and the DC offset of X''d, X''q with Ta
# (tests/app/test_emt_formulation.cpp checks them against that closed form).
# Machine: the 555 MVA, 24 kV, 60 Hz two-pole unit of Kundur 1994 Examples 3.1 and 3.2, in the
# standard parameters of Example 3.2: Xd 1.81, Xq 1.76, X'd 0.30, X'q 0.65, X''d 0.23,
# X''q 0.25, Xl 0.15, Ra 0.003, T'd0 8.0 s, T'q0 1.0 s, T''d0 0.03 s, T''q0 0.07 s; H 3.5 s.
# Unsaturated (the closed form is linear); no exciter and no governor (constant field voltage
# and mechanical power, as the expression assumes). The bus has nothing but the machine; the EMT
# node's stray conductance (simulation.emt.stray_g_pu, 1e-4 pu) is its only load, 10 kW.
name: machine_short_circuit
description: >
  Kundur's 555 MVA unit, unloaded at 1 pu; bolted three-phase short circuit at its terminals at
  t = 0.1 s, held to the end (0.6 s); EMT.

base:
  s_mva: 100
  f_hz: 60

buses:
  - {id: "1", v_kv: 24}

generators:
  - id: G1
    bus: "1"
    p_mw: 0
    v_pu: 1.0
    slack: true
    angle_deg: 0
    machine: {S_mva: 555, V_kv: 24, H_s: 3.5, D_pu: 0, Ra_pu: 0.003,
              Xd_pu: 1.81, Xq_pu: 1.76, Xl_pu: 0.15, Xd_p_pu: 0.30, Xq_p_pu: 0.65,
              Xd_pp_pu: 0.23, Xq_pp_pu: 0.25, Td0_p_s: 8.0, Tq0_p_s: 1.0,
              Td0_pp_s: 0.03, Tq0_pp_s: 0.07}

disturbances:
  - {id: SC, type: bus_fault, bus: "1", phases: abcg, t_s: 0.1, duration_s: 10, r_pu: 0.0}

simulation:
  formulation: emt
  t_end: 0.6
  rtol: 1e-6
  atol: 1e-8

record:
  dt: 1.6666666666666667e-4   # 100 samples per cycle: the per-cycle means of the test span whole cycles
  signals: [gen.G1.ia_pu, gen.G1.ib_pu, gen.G1.ic_pu, gen.G1.omega_pu, gen.G1.delta_deg]
