// Parameters of the PSS/E DC-commutator exciters IEEEX1, ESDC2A and EXDC2 (see exciter_dc.hpp for
// the model), header-only and free of engine types so the case loader can declare them without
// pulling in the model. The three share one CON list (PSS/E Model Library, IEEEX1, ESDC2A, EXDC2):
//   TR, KA, TA, TB, TC, VRMAX, VRMIN, KE, TE, KF, TF1, Switch, E1, SE(E1), E2, SE(E2)
// and differ only in the regulator limits (ESDC2A, EXDC2: VRMAX·Vt, VRMIN·Vt; IEEE 421.5-2005
// §5.2, 1981 IEEE Type DC2).
#pragma once

#include <array>
#include <string>

#include "io/fields.hpp"
#include "machines/psse_saturation.hpp"

namespace tcsim::machines {

struct DcExciterParams {
  double TR = 0.0;                  // s, transducer
  double KA = 0.0, TA = 0.0;        // regulator gain, s
  double TB = 0.0, TC = 0.0;        // s, lead-lag lag and lead
  double VRMAX = 0.0, VRMIN = 0.0;  // pu; VRMAX = 0: computed at initialisation (PSS/E rule)
  double KE = 0.0, TE = 0.0;        // exciter field constant (KE = 0: computed), s
  double KF = 0.0, TF1 = 1.0;       // rate feedback gain, s
  double Switch = 0.0;              // PSS/E CON; only 0 is defined
  double E1 = 0.0, SE1 = 0.0, E2 = 0.0, SE2 = 0.0;  // saturation points SE(E1), SE(E2)
  // What SE(E1) = 0 at the lower point means (references differ, exciter_dc.hpp): "none" = no
  // saturation (OpenIPSL's PSS/E function SE, ANDES ExcQuadSat), "quadratic" = the quadratic
  // through both points, its threshold A at E1.
  std::string saturation_se1_zero = "none";

  // DYR record order (after BUS 'NAME' ID), CONs J..J+15: the same for IEEEX1 and ESDC2A.
  static constexpr std::array<const char*, 16> kDyrFields = {
      "TR_s", "KA", "TA_s",  "TB_s",   "TC_s",  "VRMAX_pu", "VRMIN_pu", "KE",
      "TE_s", "KF", "TF1_s", "Switch", "E1_pu", "SE_E1",    "E2_pu",    "SE_E2"};

  template <class V>
  void fields(V& v) {
    using io::Num;
    v.num("TR_s", TR,
          Num{.def = 0.0, .min = 0, .doc = "voltage transducer time constant (0: none)"});
    v.num("KA", KA, Num{.min = 0, .min_open = true, .doc = "voltage regulator gain"});
    v.num("TA_s", TA, Num{.def = 0.0, .min = 0, .doc = "regulator time constant (0: algebraic)"});
    v.num("TB_s", TB,
          Num{.def = 0.0, .min = 0, .doc = "lead-lag lag time constant (TB = TC: none)"});
    v.num("TC_s", TC, Num{.def = 0.0, .min = 0, .doc = "lead-lag lead time constant"});
    v.num("VRMAX_pu", VRMAX,
          Num{.doc = "regulator upper limit, non-windup (0: computed as PSS/E does)"});
    v.num("VRMIN_pu", VRMIN,
          Num{.doc = "regulator lower limit, non-windup (VRMAX = 0: set to -VRMAX)"});
    v.num("KE", KE,
          Num{.doc = "exciter field proportional constant (0: computed so that VR0 = VRMAX/10)"});
    v.num("TE_s", TE, Num{.min = 0, .min_open = true, .doc = "exciter field time constant"});
    v.num("KF", KF, Num{.min = 0, .doc = "rate feedback gain"});
    v.num("TF1_s", TF1,
          Num{.def = 1.0, .min = 0, .doc = "rate feedback time constant (> 0 when KF > 0)"});
    v.num("Switch", Switch,
          Num{.def = 0.0, .min = 0, .max = 0, .doc = "PSS/E Switch CON: only 0 is defined"});
    v.num("E1_pu", E1,
          Num{.def = 0.0, .min = 0, .doc = "exciter voltage of the first saturation point"});
    v.num("SE_E1", SE1, Num{.def = 0.0, .min = 0, .doc = "saturation factor SE(E1)"});
    v.num("E2_pu", E2,
          Num{.def = 0.0, .min = 0, .doc = "exciter voltage of the second saturation point"});
    v.num("SE_E2", SE2, Num{.def = 0.0, .min = 0, .doc = "saturation factor SE(E2)"});
    v.text("saturation_se1_zero", saturation_se1_zero,
           {.def = "none",
            .choices = {"none", "quadratic"},
            .doc = "SE(E1) = 0: no saturation (none, OpenIPSL/ANDES) or the quadratic through both "
                   "points with its threshold at E1 (quadratic)"});
  }
  // Throws std::invalid_argument naming the offending parameters; `model` prefixes the message.
  void validate(const char* model) const;
  // SE(Efd) fitted through the points as saturation_se1_zero reads them (exciter_dc.cpp).
  QuadraticSaturation saturation() const;
};

// IEEEX1: 1979 IEEE Type 1 / 1981 IEEE DC1 with PSS/E's conventions; regulator limits constant.
struct IEEEX1Params : DcExciterParams {
  static constexpr const char* kDyrModel = "IEEEX1";
  // ANDES (ieeex1.py) multiplies the IEEEX1 regulator limits by Vt like ESDC2A; the PSS/E
  // diagram (and 421.5 DC1A) has constant limits. false = PSS/E.
  bool vr_limits_times_vt = false;
  template <class V>
  void fields(V& v) {
    DcExciterParams::fields(v);
    v.flag("vr_limits_times_vt", vr_limits_times_vt,
           {.def = false,
            .doc = "regulator limits times Vt as ANDES does (PSS/E, default: constant)"});
  }
};

// ESDC2A: IEEE 421.5-2005 DC2A, regulator limits proportional to the terminal voltage.
struct ESDC2AParams : DcExciterParams {
  static constexpr const char* kDyrModel = "ESDC2A";
};

// EXDC2: 1981 IEEE Type DC2 (IEEE 421.5-1992 DC2A) as PSS/E's EXDC2; the ESDC2A equations, limits
// proportional to the terminal voltage (exciter_dc.hpp states the mapping).
struct EXDC2Params : DcExciterParams {
  static constexpr const char* kDyrModel = "EXDC2";
};

}  // namespace tcsim::machines
