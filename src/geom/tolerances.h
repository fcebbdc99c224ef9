// boundlod::geom — every tolerance that guards the guarantee, with the reason for its value.
//
// Two kinds of numbers live here:
//  * PROVEN bounds (kUnitRoundoff, gamma_n, the predicate error constants): forward error bounds
//    of IEEE-754 binary64 arithmetic with round-to-nearest and no fused multiply-add (the build
//    sets -ffp-contract=off, see the top-level CMakeLists.txt). A predicate that uses them answers
//    a sign only when it is certain.
//  * HEURISTIC tolerances of the small LPs (kLp*). The LPs only FIND candidates (a projection
//    direction, a kernel point, a vertex height); the caller re-checks every candidate with the
//    exact-sign predicates, so these numbers affect how often a good candidate is found, never
//    whether an accepted collapse is valid.
//
// grep for "tolerances.h" to find every decision that depends on these numbers.
#pragma once

namespace boundlod::geom {

// ---- Proven floating-point bounds ------------------------------------------------------------

// u = 2^-53: unit roundoff of binary64, |fl(x op y) - (x op y)| <= u |x op y| for + - * / when
// the result is in the normal range. (Shewchuk calls this epsilon; it is half of DBL_EPSILON.)
inline constexpr double kUnitRoundoff = 0x1p-53;

// gamma_n = n u / (1 - n u): Higham, "Accuracy and Stability of Numerical Algorithms", Lemma 3.1.
// prod (1 + d_i)^(+-1) over n roundings lies in [1 - gamma_n, 1 + gamma_n]. A dot product of n
// terms computed left to right has |fl(x.y) - x.y| <= gamma_n * sum |x_i y_i| (Higham eq. 3.5).
constexpr double gamma_n(int n) { return n * kUnitRoundoff / (1.0 - n * kUnitRoundoff); }

// eta = 2^-1075, half the smallest subnormal: in the subnormal range a product has an ABSOLUTE
// error up to eta instead of a relative one (sums and differences are exact there, because
// gradual underflow makes them representable). Each predicate adds a small absolute guard, a
// multiple of eta, so that its bound also holds for tiny inputs; for inputs of normal magnitude
// the guard is far below one ulp of the relative bound and costs nothing. (eta itself is not
// representable, so the guards below are written as powers of two >= the needed multiple.)
// The guards are chosen as NORMAL numbers (>= 2^-1022), far above the few eta needed, so that a
// predicate never does subnormal arithmetic on ordinary inputs (x86 microcode assists made
// orient3d 10x slower with a subnormal guard). The price: inputs whose products are below
// ~2^-950 always give Uncertain, which normalised models never produce.

// orient2d: Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
// Predicates" (1997), section 4.3: with detleft = (ax-cx)(by-cy), detright = (ay-cy)(bx-cx)
// computed in floating point, |fl(detleft - detright) - exact| <= (3u + 16u^2)(|detleft| +
// |detright|), the sum of absolute values also computed in floating point ("ccwerrboundA").
// The 16u^2 term absorbs the rounding of the bound computation itself.
inline constexpr double kOrient2dErrBound = (3.0 + 16.0 * kUnitRoundoff) * kUnitRoundoff;
// Absolute part for underflow: two products, each <= eta, times (1 + u) for the final
// subtraction: <= 3 eta. We use 2^-1000 (normal, see above).
inline constexpr double kOrient2dUnderflowGuard = 0x1p-1000;

// orient3d: same paper, "o3derrboundA" = (7u + 56u^2) times the permanent
// |adz|(|bdx cdy| + |cdx bdy|) + |bdz|(|cdx ady| + |adx cdy|) + |cdz|(|adx bdy| + |bdx ady|).
inline constexpr double kOrient3dErrBound = (7.0 + 56.0 * kUnitRoundoff) * kUnitRoundoff;
// Absolute part for underflow: the six 2x2 products contribute <= 2 eta per minor, multiplied by
// the third coordinate difference (<= M = max |coordinate difference|), plus three more products:
// <= (6M + 3) eta (1 + 4u). For M <= 2^60 that is < 2^63 eta = 2^-1012, and the constant guard
// 2^-1000 is used; beyond, 2^-1069 (1 + M) = 64 eta (1 + M) computed in floating point (a normal
// number there; its own rounding loses < 2 eta, far below the spare).
inline constexpr double kOrient3dUnderflowGuard = 0x1p-1000;
inline constexpr double kOrient3dUnderflowGuardMaxDiff = 0x1p60;
inline constexpr double kOrient3dUnderflowGuardScale = 0x1p-1069;

// Dot product of 3 terms: the error is <= gamma_3 S with S = sum |a_i b_i| exactly; S computed in
// floating point is >= (1 - gamma_3) S, and the multiplication by the constant loses a factor
// (1 - u). So the constant must be >= gamma_3 / ((1 - gamma_3)(1 - u)) = 3u (1 + 7u + O(u^2)).
// (3 + 32u) u is exactly representable and larger.
inline constexpr double kDot3ErrBound = (3.0 + 32.0 * kUnitRoundoff) * kUnitRoundoff;
// Three products, each with absolute underflow error <= eta (<= 4 eta with the sums): 2^-1000.
inline constexpr double kDot3UnderflowGuard = 0x1p-1000;

// Affine form c + sum_{i<n} a_i x_i, evaluated left to right starting from c: m = n + 1 terms.
// Needed constant gamma_m / ((1 - gamma_m)(1 - u)) = m u / ((1 - 2 m u)(1 - u)); for m <= 2^20
// the value m u (1 + 4 (m + 1) u) exceeds it, and is computed from exact operations except for
// one addition and one multiplication, whose roundings the spare 2 m u of slack absorbs.
// The absolute underflow guard: <= 2 eta per product, 2 n eta <= 2^-1067 for n <= 64; 2^-1000.
inline constexpr int kAffineMaxTerms = 64;
constexpr double affine_error_bound(int n) {
  const double m = n + 1;
  return (m * kUnitRoundoff) * (1.0 + 4.0 * (m + 1) * kUnitRoundoff);
}
inline constexpr double kAffineUnderflowGuard = 0x1p-1000;

// ---- Heuristic tolerances of the small LPs (src/geom/lp.h) ----------------------------------
// These never decide validity: every LP answer is re-verified by the caller with the predicates.

// Largest number of constraints the LPs accept (fixed stack arrays, no allocation). An edge
// neighbourhood has a few dozen triangles; 256 leaves room for high-valence vertices.
inline constexpr int kLpMaxConstraints = 256;

// A constraint a.x <= b counts as violated at x when a.x - b > kLpFeasibilityTol *
// (sum |a_j x_j| + |b|): relative to the magnitude of the terms, i.e. to the size of the rounding
// errors of the evaluation. 1e-12 is ~4500 ulps: above the error accumulated through at most 4
// levels of projection for reasonably conditioned constraints (tens to hundreds of ulps), yet
// small enough that a real violation is still seen at points far out on the box (at |x| ~ 1e9,
// the implicit box, it resolves ~2e-3 on unit-scale data). A looser value (1e-9 was tried)
// accepts real violations at far-away box vertices and then misreports disjoint parallel
// half-planes as Unbounded.
inline constexpr double kLpFeasibilityTol = 1e-12;

// When a constraint is projected onto another's hyperplane, each new coefficient is a difference
// of two terms; it is set to exactly 0 when |difference| <= kLpCancellationTol * (|t1| + |t2|).
// This turns parallel constraints (which project to 0 . y <= b') into exact "always true" or
// "infeasible" rows instead of rows with noise coefficients ~1e-17 whose ratios b'/a' are
// meaningless. 64 u ~ 7e-15: a few ulps of cancellation noise, no real geometry.
inline constexpr double kLpCancellationTol = 64 * kUnitRoundoff;

// When no box is given, the LP runs inside an implicit box |x_j| <= kLpImplicitBox and reports
// Unbounded when the optimum grows with the box. Inputs are normalised (unit-scale coordinates),
// so 2^30 ~ 1e9 acts as infinity while keeping the feasibility test meaningful at the box (see
// kLpFeasibilityTol). An optimum beyond it is reported as Unbounded.
inline constexpr double kLpImplicitBox = 0x1p30;

}  // namespace boundlod::geom
