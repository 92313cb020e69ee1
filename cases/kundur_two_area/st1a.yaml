# Kundur two-area system as manual_excitation.yaml, with IEEE ST1A thyristor exciters on all four
# machines: KA = 200, TR = 0.01 s, TA = 0, no transient gain reduction (TB = TC), no PSS;
# limits from PES-TR18 Table 4 via [C] (docs/data-sources.md): VA, VR within ±4.
extends: manual_excitation.yaml
name: kundur_st1a

generators:
  - {id: G1, exciter_st1a: &st1a {KA: 200, TR_s: 0.01, TA_s: 0, TB_s: 0, TC_s: 0,
                                  VAmax_pu: 4, VAmin_pu: -4, VRmax_pu: 4, VRmin_pu: -4}}
  - {id: G2, exciter_st1a: *st1a}
  - {id: G3, exciter_st1a: *st1a}
  - {id: G4, exciter_st1a: *st1a}
