// Single knife-edge diffraction loss, Recommendation ITU-R P.526-14, Annex 1:
// Fresnel integrals (Sec. 2.7), the diffraction parameter v (Sec. 4.1, eq. 26)
// and the loss J(v) (Sec. 4.1, eqs. 31 and 32).
//
// The paper (Sec. IV) models shadowing by "the obstructions occurring in the
// first Fresnel zone and the Fresnel zone radius"; J(v) is the standard way of
// turning an obstruction's depth into the first zone into decibels.
#pragma once

#include <array>

#include "swarmnet/core/enum-names.h"

namespace swarmnet {

// Below this v the approximate loss is defined as 0 dB (P.526-14 eq. 32) and
// the obstruction model treats an edge as not obstructing at all.
inline constexpr double kKnifeEdgeNoLossV = -0.78;

enum class KnifeEdgeMethod {
  kExact,   // from the Fresnel integrals (eq. 31); ripples slightly below 0 dB for v < -0.7
  kApprox,  // P.526 closed form (eq. 32), 0 dB for v <= -0.78
};

template <>
struct EnumNames<KnifeEdgeMethod> {
  static constexpr std::array<EnumName<KnifeEdgeMethod>, 2> kTable{{
      {KnifeEdgeMethod::kExact, "exact"},
      {KnifeEdgeMethod::kApprox, "approx"},
  }};
};

struct FresnelCS {
  double c;  // C(x) = integral_0^x cos(pi t^2 / 2) dt
  double s;  // S(x) = integral_0^x sin(pi t^2 / 2) dt
};

// Both Fresnel integrals (odd functions, tending to 0.5 as x -> +inf) with
// absolute error below 1e-13 for all finite x: power series for |x| <= 1.5
// and, above, the continued fraction of erfc at z = (sqrt(pi)/2)(1 - i) x
// evaluated by the modified Lentz method (Abramowitz & Stegun 7.3.22 and
// 7.1.15; Press et al., Numerical Recipes 2nd ed., Sec. 6.9).
FresnelCS FresnelIntegrals(double x);

// J(v) in dB from the Fresnel integrals, P.526-14 eq. (31):
//   J(v) = -20 log10( sqrt((1 - C(v) - S(v))^2 + (C(v) - S(v))^2) / 2 ).
double KnifeEdgeLossExactDb(double v);

// P.526-14 eq. (32): 6.9 + 20 log10( sqrt((v - 0.1)^2 + 1) + v - 0.1 ) for
// v > -0.78, else 0 dB.
double KnifeEdgeLossApproxDb(double v);

double KnifeEdgeLossDb(double v, KnifeEdgeMethod method);

// Radius of the first Fresnel ellipsoid at distances d1, d2 from the two ends
// (P.526-14 eq. 2 with n = 1): sqrt(lambda d1 d2 / (d1 + d2)). Metres in, out.
double FirstFresnelZoneRadius(double wavelength_m, double d1_m, double d2_m);

// v = h sqrt(2 (d1 + d2) / (lambda d1 d2)) = sqrt(2) h / r1 (P.526-14 eq. 26);
// h > 0 when the edge blocks the line of sight.
double DiffractionParameter(double h_m, double wavelength_m, double d1_m, double d2_m);

}  // namespace swarmnet
