# Kundur two-area system with ST1A exciters (st1a.yaml) and a speed-input PSS on every machine,
# built from the lead_lag controller: Kundur Example 12.6 PSS data via [C] Table 5
# (docs/data-sources.md): KS = 20, TW = 10 s, T1 = 0.05 s, T2 = 0.02 s,
# T3 = 3 s, T4 = 5.4 s, output limits +-0.05 pu (LSmax/LSmin). Input: rotor speed deviation (pu);
# output: the exciter's supplementary input Vs at its voltage-error summing point.
extends: st1a.yaml
name: kundur_st1a_pss

controllers:
  - {id: pss1, type: lead_lag, input: gen.G1.omega, actuator: gen.G1.vs,
     lead_lag: &pss {K: 20, Tw_s: 10, T1_s: 0.05, T2_s: 0.02, T3_s: 3.0, T4_s: 5.4, u_min: -0.05, u_max: 0.05}}
  - {id: pss2, type: lead_lag, input: gen.G2.omega, actuator: gen.G2.vs, lead_lag: *pss}
  - {id: pss3, type: lead_lag, input: gen.G3.omega, actuator: gen.G3.vs, lead_lag: *pss}
  - {id: pss4, type: lead_lag, input: gen.G4.omega, actuator: gen.G4.vs, lead_lag: *pss}
