/* t-thin.c -- the thin compressible coating (Winkler, eq. W) against
 * references that do not come from the solver:
 *
 *  - small Lambda: the outer (contact) solution of the thin film.  With
 *    h = Lambda^(1/2) H(x), p = 1 - x^2 + Lambda^(1/2) (H - C1) and
 *    c = 1 - C1 Lambda^(1/2), the first integral of (R) in |x| < 1 becomes
 *    the cubic -2 x H^3 = H - H_s.  Its root branch through H = H_s at x = 0
 *    reaches the inlet edge x = -1 only if the two positive roots there
 *    merge (a fold), which selects H_s = sqrt(6)/9, H(-1) = 1/sqrt(6).  The
 *    load (L) at order Lambda^(1/2) gives C1 = (1/2) Int H, and
 *    A = Lambda^(1/2) Int -2x H, B = Lambda^(1/2) Int 1/H.  Computed here by
 *    bisection and quadrature.  The leading corrections are of relative
 *    order Lambda^(1/3) (the Riccati/Airy region x + 1 ~ Lambda^(1/3) where
 *    the inlet layer passes the fold) and Lambda^(1/2) (the edge layers);
 *  - large Lambda: the small-deformation laws of doc/model.md sec. 4,
 *    c ~ -(pi/128)^(2/7) Lambda^(4/7) and the torque-free rotation
 *    Omega = 7/(3 pi^(10/7)) lambda^(1/7) (Rallabandi et al. 2017);
 *  - the observed order of the scheme (2) on nested grids;
 *  - the discrete load and flux balance, bounded by the residual test;
 *  - identities: the torque formula of sec. 3 with the thin constants, and
 *    A = -2 E (integrate A = Int h p' by parts with h' = 2x + p', eq. W).
 * The manufactured solution of the thin coating is in t-reynolds.c. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "solver_impl.h"
#include "tap.h"

/* ---- the small-Lambda outer solution ------------------------------------ */

#define H_S (0.2721655269759087) /* sqrt(6)/9, the fold value */

/* Root of -2 x H^3 - H + H_s = 0 on the branch through H_s at x = 0:
 * in (0, H_s) for x >= 0, in (H_s, 1/sqrt(6|x|)) for x < 0. */
static double outer_H(double x)
{
  double lo = x >= 0 ? 0.0 : H_S, hi = x >= 0 ? H_S : 1 / sqrt(-6 * x);
  for (int k = 0; k < 80; k++) { /* 2^-80 < eps: bisection to round-off */
    double m = 0.5 * (lo + hi);
    if (-2 * x * m * m * m - m + H_S > 0)
      lo = m;
    else
      hi = m;
  }
  return 0.5 * (lo + hi);
}

typedef struct {
  double C1, A1, B1;
} outer_consts;

/* x = -cos t, midpoint rule in t: H has a square-root fold at x = -1,
 * smooth in t, so the rule converges spectrally; 4000 points give ~1e-12. */
static outer_consts outer_constants(void)
{
  outer_consts k = {0, 0, 0};
  int N = 4000;
  for (int i = 0; i < N; i++) {
    double t = M_PI * (i + 0.5) / N, x = -cos(t), w = sin(t) * M_PI / N;
    double H = outer_H(x);
    k.C1 += 0.5 * H * w;
    k.A1 += -2 * x * H * w;
    k.B1 += w / H;
  }
  return k;
}

/* ---- solves -------------------------------------------------------------- */

static int solve_fixed(double Lambda, size_t n, double X, double T,
                       ehl_result *r, ehl_solver **keep)
{
  ehl_options o;
  ehl_solver *s = NULL;
  int rc;
  ehl_options_default(&o);
  o.problem.substrate = EHL_THIN;
  o.tuning.n = n;
  o.problem.x_min = -X;
  o.problem.x_max = X;
  rc = ehl_solver_create(&o, Lambda, &s);
  if (rc == EHL_SUCCESS)
    rc = ehl_solve_continuation(s, Lambda, T, r);
  if (keep)
    *keep = s;
  else
    ehl_solver_free(s);
  return rc;
}

static int compute(double Lambda, double T, ehl_result *r)
{
  ehl_options o;
  ehl_options_default(&o);
  o.problem.substrate = EHL_THIN;
  /* the default domain of the uniform grid (32 L) truncates Omega by
   * ~1e-3 at Lambda = 1e5 (its error budget's domain part, and the graded
   * grid's 128 L): more than the deviations below resolve */
  if (Lambda >= 100)
    o.problem.domain_factor = 128;
  return ehl_compute(&o, Lambda, T, r);
}

static double local_slope(double y1, double y2, double L1, double L2)
{
  return log(y2 / y1) / log(L2 / L1);
}

/* ---- small Lambda: dry limit, approach rates, scalings ------------------- */

#define NSMALL 4

static void small_lambda(void)
{
  /* Domain [-4, 4]: its truncation changes c, A, B by < 6e-8 relative at
   * Lambda <= 1e-2 (measured by doubling at equal spacing).  The grids put
   * 26 to 100 points across the layer width Lambda^(1/2). */
  const double L[NSMALL] = {1e-5, 1e-4, 1e-3, 1e-2}, X = 4;
  const size_t n[NSMALL] = {65537, 32769, 16385, 8193};
  outer_consts k = outer_constants();
  double dc[NSMALL], dh[NSMALL], dA[NSMALL], dB[NSMALL], A[NSMALL],
      B[NSMALL], w[NSMALL], e1[NSMALL], e2[NSMALL];
  int all = 1, resolved = 1;
  diag("outer solution: H_s = sqrt(6)/9 = %.10f, C1 = %.10f, A1 = %.10f, "
       "B1 = %.10f", H_S, k.C1, k.A1, k.B1);
  for (int j = 0; j < NSMALL; j++) {
    ehl_result rf, rc;
    ehl_solver *s = NULL;
    double sq = sqrt(L[j]), c, h0, worst = 0;
    int ok_f = solve_fixed(L[j], n[j], X, 0.0, &rf, &s) == EHL_SUCCESS;
    int ok_c = solve_fixed(L[j], (n[j] + 1) / 2, X, 0.0, &rc, NULL) ==
               EHL_SUCCESS;
    all = all && ok_f && ok_c;
    /* Richardson (order 2) from the nested grids n and (n+1)/2 */
    c = rf.c.value + (rf.c.value - rc.c.value) / 3;
    h0 = rf.h0.value + (rf.h0.value - rc.h0.value) / 3;
    A[j] = rf.A.value + (rf.A.value - rc.A.value) / 3;
    B[j] = rf.B.value + (rf.B.value - rc.B.value) / 3;
    w[j] = rf.inlet_width.value;
    dc[j] = (1 - c) / sq / k.C1 - 1;
    dh[j] = h0 / sq / H_S - 1;
    dA[j] = A[j] / sq / k.A1 - 1;
    dB[j] = B[j] / sq / k.B1 - 1;
    /* the grid differences must be far below the deviations measured */
    worst = fmax(worst, fabs(rf.c.value - rc.c.value) / (sq * k.C1) / fabs(dc[j]));
    worst = fmax(worst, fabs(rf.h0.value - rc.h0.value) / (sq * H_S) / fabs(dh[j]));
    worst = fmax(worst, fabs(rf.A.value - rc.A.value) / (sq * k.A1) / fabs(dA[j]));
    worst = fmax(worst, fabs(rf.B.value - rc.B.value) / (sq * k.B1) / fabs(dB[j]));
    resolved = resolved && worst < 0.1;
    diag("Lambda=%g n=%zu: (1-c)/sqrt(L) %.6f (dev %+.3e), h(0)/sqrt(L) "
         "%.6f (%+.3e), A/sqrt(L) %.6f (%+.3e), B/sqrt(L) %.6f (%+.3e), "
         "inlet width/sqrt(L) %.4f; grid diff / dev <= %.1e",
         L[j], n[j], (1 - c) / sq, dc[j], h0 / sq, dh[j], A[j] / sq, dA[j],
         B[j] / sq, dB[j], w[j] / sq, worst);
    /* p against the dry 1 - x^2 and the two-term outer expansion, on the
     * contact away from the edge layers */
    e1[j] = e2[j] = 0;
    if (s) {
      const double *p = ehl_solver_state(s);
      for (size_t i = 0; i < s->n; i++) {
        double x = s->x[i], dry = 1 - x * x;
        if (fabs(x) > 0.5)
          continue;
        e1[j] = fmax(e1[j], fabs(p[i] - dry));
        e2[j] = fmax(e2[j], fabs(p[i] - dry - sq * (outer_H(x) - k.C1)));
      }
    }
    ehl_solver_free(s);
  }
  ok(all, "thin Lambda = 1e-5 .. 1e-2 converge on [-4, 4]");
  ok(resolved, "grid differences (n vs n/2) < 0.1 x every deviation below "
     "(the deviations are physics, not discretization)");

  /* dry limit: c -> 1 and p -> 1 - x^2, at the film scaling Lambda^(1/2) */
  ok(dc[0] > 0 && dc[0] < dc[1] && dc[1] < dc[2] && dc[2] < dc[3],
     "(1 - c)/Lambda^(1/2) -> C1 = %.6f: relative deviation shrinks "
     "%.3e > %.3e > %.3e > %.3e (Lambda 1e-2 .. 1e-5)", k.C1, dc[3], dc[2],
     dc[1], dc[0]);
  for (int j = 0; j + 2 < NSMALL; j++) {
    double g = local_slope(dc[j], dc[j + 1], L[j], L[j + 1]);
    ok(g > 1.0 / 3 && g < 0.5,
       "c: deviation from C1 ~ Lambda^%.3f over %g..%g, in (1/3, 1/2): "
       "fold region Lambda^(1/3) leads, edge layers Lambda^(1/2) follow with "
       "the same sign", g, L[j], L[j + 1]);
  }
  ok(e1[0] < e1[1] && e1[1] < e1[2] && e1[2] < e1[3],
     "p -> 1 - x^2 on |x| <= 1/2: max deviation %.2e > %.2e > %.2e > %.2e",
     e1[3], e1[2], e1[1], e1[0]);
  {
    double g = local_slope(e1[0], e1[2], L[0], L[2]);
    ok(fabs(g - 0.5) < 0.05,
       "max |p - (1 - x^2)| on |x| <= 1/2 ~ Lambda^%.3f (1e-5..1e-3), "
       "window 1/2 +- 0.05 (half the gap to the thick 2/5)", g);
  }
  ok(e2[0] < 0.1 * e1[0] && e2[0] < e2[1] && e2[1] < e2[2],
     "p - 1 + x^2 - Lambda^(1/2) (H - C1) on |x| <= 1/2: %.2e > %.2e > %.2e "
     "shrinks and is < 0.1 x |p - (1 - x^2)| = %.2e at 1e-5 (the outer "
     "correction is the leading one)", e2[2], e2[1], e2[0], 0.1 * e1[0]);

  /* the film: h(0) -> H_s Lambda^(1/2), the fold selection */
  ok(dh[0] > 0 && dh[0] < dh[1] && dh[1] < dh[2] && dh[2] < dh[3],
     "h(0)/Lambda^(1/2) -> H_s = sqrt(6)/9: deviation shrinks %.3e > %.3e > "
     "%.3e > %.3e", dh[3], dh[2], dh[1], dh[0]);
  {
    double g = local_slope(dh[0], dh[1], L[0], L[1]);
    ok(g > 1.0 / 3 && g < 0.5,
       "h(0): deviation ~ Lambda^%.3f over 1e-5..1e-4, in (1/3, 1/2) "
       "(fold Lambda^(1/3), edge layers Lambda^(1/2))", g);
  }

  /* A and B ~ Lambda^(1/2) with the outer prefactors */
  ok(fabs(dB[0]) < fabs(dB[1]) && fabs(dB[1]) < fabs(dB[2]) &&
         fabs(dB[2]) < fabs(dB[3]),
     "B/Lambda^(1/2) -> B1 = %.6f: |deviation| shrinks %.3e > %.3e > %.3e > "
     "%.3e (two corrections of opposite sign: Lambda log Lambda from the "
     "film outside |x| < 1, Lambda^(1/3) from the fold)", k.B1,
     fabs(dB[3]), fabs(dB[2]), fabs(dB[1]), fabs(dB[0]));
  ok(dA[0] > 0 && dA[0] < dA[1] && dA[1] < dA[2] && dA[2] < dA[3],
     "A/Lambda^(1/2) -> A1 = %.6f: deviation shrinks %.3f > %.3f > %.3f > "
     "%.3f (A = -2E is the small antisymmetric part, so its corrections "
     "are large)", k.A1, dA[3], dA[2], dA[1], dA[0]);
  {
    double g = local_slope(dA[0], dA[1], L[0], L[1]);
    ok(g > 1.0 / 3 && g < 0.5,
       "A: deviation ~ Lambda^%.3f over 1e-5..1e-4, in (1/3, 1/2)", g);
  }
  /* local log-log slopes over 1e-4 .. 1e-2 (indices 1..3) */
  for (int j = 1; j + 1 < NSMALL; j++) {
    double sB = local_slope(B[j], B[j + 1], L[j], L[j + 1]);
    double sw = local_slope(w[j], w[j + 1], L[j], L[j + 1]);
    ok(fabs(sB - 0.5) < 0.05,
       "B ~ Lambda^%.4f over %g..%g: window 1/2 +- 0.05 (half the gap to the "
       "thick 2/5)", sB, L[j], L[j + 1]);
    ok(fabs(sw - 0.5) < 0.05,
       "inlet layer width ~ Lambda^%.4f over %g..%g: window 1/2 +- 0.05 "
       "(thick: 2/5)", sw, L[j], L[j + 1]);
  }
  {
    /* A's local slope is not 1/2 yet at 1e-4..1e-2: A1 = 0.07 is small and
     * A = A1 Lambda^(1/2) (1 + dA) with dA = 0.9 .. 5.5 there; the slope
     * 1/2 + d ln(1 + dA)/d ln Lambda falls toward 1/2 as Lambda -> 0 */
    double s0 = local_slope(A[0], A[1], L[0], L[1]);
    double s1 = local_slope(A[1], A[2], L[1], L[2]);
    double s2 = local_slope(A[2], A[3], L[2], L[3]);
    ok(s2 > s1 && s1 > s0 && s0 > 0.5,
       "A's local slope falls toward 1/2 as Lambda -> 0: %.3f (1e-3..1e-2) > "
       "%.3f (1e-4..1e-3) > %.3f (1e-5..1e-4) > 1/2", s2, s1, s0);
  }
}

/* ---- large Lambda: small deformation, torque-free rotation --------------- */

static void large_lambda(void)
{
  const double L[] = {1e2, 1e3, 1e4, 1e5};
  const double kO = 7 / (3 * pow(M_PI, 10.0 / 7)), kc = pow(M_PI / 128, 2.0 / 7);
  double dO[4], eO[4], dc[4], ec[4];
  int all = 1;
  for (int j = 0; j < 4; j++) {
    ehl_result r;
    double ref, cref;
    all = all && compute(L[j], 0.0, &r) == EHL_SUCCESS;
    ref = kO * pow(r.lambda.value, 1.0 / 7);
    cref = -kc * pow(L[j], 4.0 / 7);
    dO[j] = fabs(r.Omega.value / ref - 1);
    eO[j] = r.Omega.error / ref; /* Omega's error bar, relative */
    dc[j] = fabs(r.c.value / cref - 1);
    ec[j] = r.c.error / fabs(cref);
    diag("Lambda=%g: Omega %.8g +- %.1e, lambda %.8g, 7/(3 pi^(10/7)) "
         "lambda^(1/7) = %.8g, rel dev %.3e +- %.1e; c %.8g vs %.8g, rel dev "
         "%.3e +- %.1e", L[j], r.Omega.value, r.Omega.error, r.lambda.value,
         ref, dO[j], eO[j], r.c.value, cref, dc[j], ec[j]);
  }
  ok(all, "thin Lambda = 1e2 .. 1e5 converge (ehl_compute, tol 1e-6)");
  /* each deviation must be smaller than the previous one by more than the
   * two error bars (Omega = (Lambda/2)(1 - 3A/B) cancels: its error bar is
   * Lambda/B times those of A and B) */
  for (int j = 0; j + 1 < 4; j++) {
    ok(dO[j + 1] + eO[j + 1] < dO[j] - eO[j],
       "torque-free Omega -> 7/(3 pi^(10/7)) lambda^(1/7): deviation "
       "shrinks from %.3e +- %.1e (Lambda %g) to %.3e +- %.1e (Lambda %g)",
       dO[j], eO[j], L[j], dO[j + 1], eO[j + 1], L[j + 1]);
    ok(dc[j + 1] + ec[j + 1] < dc[j] - ec[j],
       "c -> -(pi/128)^(2/7) Lambda^(4/7): deviation shrinks from %.3e to "
       "%.3e (Lambda %g to %g; error bars %.1e, %.1e)", dc[j], dc[j + 1],
       L[j], L[j + 1], ec[j], ec[j + 1]);
  }
}

/* ---- observed order on nested grids -------------------------------------- */

static void grid_order(void)
{
  /* Nested grids n_k = 2^k m + 1 on the domain of the default rule, the
   * coarsest with at least 16 points across the layer width w.  The
   * observed order from grids (k, k+1, k+2) is p1, from (k+1 .. k+3) p2.
   * If p - 2 shrinks geometrically by a factor rho per halving, with rho
   * from 1.5 to 4 (next error terms dx^3 to dx^4, slack below 2 for mixed
   * terms), its limit lies in [p2 - 2d, p2 - d/3], d = p1 - p2: 2 must lie
   * there, and p2 must be nearer 2 than p1. */
  const double L[] = {1e-2, 10};
  const double X[] = {8, 32 * sqrt(pow(M_PI / 128, 2.0 / 7) * pow(10, 4.0 / 7))};
  for (int l = 0; l < 2; l++) {
    double q[3][4], w = fmin(1.0, sqrt(L[l]));
    size_t m = 2048;
    int all = 1;
    while (2 * X[l] / m > w / 16)
      m *= 2;
    for (int k = 0; k < 4; k++) {
      ehl_result r;
      all = all && solve_fixed(L[l], (m << k) + 1, X[l], 0.0, &r, NULL) ==
                       EHL_SUCCESS;
      q[0][k] = r.c.value;
      q[1][k] = r.A.value;
      q[2][k] = r.B.value;
    }
    ok(all, "thin Lambda=%g: 4 nested grids from n=%zu converge", L[l], m + 1);
    for (int f = 0; f < 3; f++) {
      const char *name[] = {"c", "A", "B"};
      double p1 = log2((q[f][0] - q[f][1]) / (q[f][1] - q[f][2]));
      double p2 = log2((q[f][1] - q[f][2]) / (q[f][2] - q[f][3]));
      double d = p1 - p2, lo = fmin(p2 - 2 * d, p2 - d / 3),
             hi = fmax(p2 - 2 * d, p2 - d / 3);
      ok(lo <= 2 && 2 <= hi && fabs(p2 - 2) < fabs(p1 - 2),
         "thin Lambda=%g: observed order of %s %.3f (coarser triple %.3f) "
         "-> 2: limit in [%.3f, %.3f] for a geometric approach, ratio 1.5..4",
         L[l], name[f], p2, p1, lo, hi);
    }
  }
}

/* ---- balances and identities --------------------------------------------- */

static void balances(void)
{
  const double L[] = {1e-2, 1, 100};
  for (int l = 0; l < 3; l++) {
    ehl_options o;
    ehl_solver *s = NULL;
    ehl_family *family = NULL;
    ehl_result r, rT;
    double T = -0.1, Tback, mag_sum = 0, Qmax = 0, prev = 0;
    int rc;
    ehl_options_default(&o);
    o.problem.substrate = EHL_THIN;
    rc = ehl_family_create(&o, &family);
    if (rc == EHL_SUCCESS)
      rc = ehl_family_compute(family, L[l], 0.0, &r);
    s = (ehl_solver *)ehl_family_finest(family);
    ok(rc == EHL_SUCCESS && s, "thin Lambda=%g: ehl_compute n=%zu", L[l], r.n);
    if (!s) {
      ehl_family_free(family);
      continue;
    }
    /* the residual test bounds each cell's flux imbalance by rtol times
     * its flux terms, so the first integral h^3 p' - Lambda h = const
     * holds to rtol times their sum over the cells */
    {
      double *u = ehl_solver_state(s);
      ehl_film(s, u, u[s->n], s->delta, s->h);
      for (size_t i = 0; i + 1 < s->n; i++) {
        double pois, cou, mag;
        ehl_face_terms(s, u, s->h, i, &pois, &cou);
        mag = fabs(pois) + fabs(cou);
        if (i >= 1)
          mag_sum += mag + prev;
        prev = mag;
        Qmax = fmax(Qmax, fabs(pois - cou));
      }
    }
    ok(r.load_error <= o.tuning.rtol,
       "thin Lambda=%g: load |Int p - 4/3| / (4/3) = %.2e <= rtol %.0e "
       "(the load row is in the residual test)",
       L[l], r.load_error, o.tuning.rtol);
    ok(r.flux_error <= o.tuning.rtol * mag_sum / Qmax,
       "thin Lambda=%g: first integral, flux spread %.2e <= rtol sum|flux "
       "terms| / |Q| = %.2e",
       L[l], r.flux_error, o.tuning.rtol * mag_sum / Qmax);
    /* A = -2E: Int h p' = -Int p h' and h' = 2x + p' (eq. W) */
    is_abs(r.A.value, -2 * r.E.value,
           r.A.error + 2 * r.E.error + 16 * DBL_EPSILON * fabs(r.A.value),
           "thin Lambda=%g: A = -2E (by parts with eq. W), within the error "
           "bars", L[l]);
    /* torque round trip with the thin constants of sec. 3 */
    ehl_apply_torque(&r, T);
    Tback = 3.0 / 16 *
            (r.A.value - (L[l] - 2 * r.Omega.value) / (3 * L[l]) * r.B.value);
    is_abs(Tback, T, 64 * DBL_EPSILON * (fabs(r.A.value) + fabs(r.B.value)),
           "thin Lambda=%g: T = (3/16)(A - (Lambda - 2 Omega)/(3 Lambda) B) "
           "from Omega(T = %g) (64 eps (|A| + |B|), cancellation)", L[l], T);
    rc = ehl_compute(&o, L[l], T, &rT);
    is_abs(rT.Omega.value, r.Omega.value,
           r.Omega.error + rT.Omega.error,
           "thin Lambda=%g: Omega from a solve at T = %g equals the T = 0 "
           "solve post-processed (the torque does not enter eq. R)", L[l], T);
    ehl_family_free(family);
  }
}

/* Near dry the position of p's maximum and the moment E are small, and a
 * bar relative to them falls below the rounding they are read to: at
 * Lambda = 1e-10 the default run's x_p_max (-2.0e-7) and E (-3.5e-7) had
 * bars of 7.9e-15 and 1.3e-16 and were 1.3e-14 and 6e-16 from the fixed
 * n = 25600 and 51200 runs.  The bars now hold a rounding floor in the
 * contact's units (budget.c); every finer run is within them. */
static void near_dry_rounding(void)
{
  ehl_options o;
  ehl_result r, f;
  size_t nf[] = {12800, 25600, 51200};
  int rc;
  ehl_options_default(&o);
  o.problem.substrate = EHL_THIN;
  o.tuning.grid = EHL_GRID_GRADED;
  rc = ehl_compute(&o, 1e-10, 0.0, &r);
  ok(rc == EHL_SUCCESS, "thin Lambda = 1e-10: default run, status %d", rc);
  for (size_t k = 0; k < sizeof nf / sizeof nf[0]; k++) {
    o.tuning.n = nf[k];
    rc = ehl_compute(&o, 1e-10, 0.0, &f);
    ok(rc == EHL_SUCCESS &&
           fabs(r.x_p_max.value - f.x_p_max.value) <= r.x_p_max.error &&
           fabs(r.E.value - f.E.value) <= r.E.error,
       "thin Lambda = 1e-10 on n = %zu (status %d): x_p_max %.12e and E "
       "%.12e within the default run's bars (%.12e +- %.1e, %.12e +- %.1e)",
       nf[k], rc, f.x_p_max.value, f.E.value, r.x_p_max.value,
       r.x_p_max.error, r.E.value, r.E.error);
  }
}

/* --n 200 keeps two levels (the coarser ones fail), and both put h's
 * minimum on one node: its place's bar, their difference, was 1.1e-13
 * where the limit is 0.02 away.  A place on two levels takes the coarser
 * grid's spacing into its bar (estimate.c): the default run's x_h_min and
 * x_p_max lie within the n = 200 bars. */
static void two_level_places(void)
{
  ehl_options o;
  ehl_result r, c;
  int rc, rcc;
  ehl_options_default(&o);
  o.problem.substrate = EHL_THIN;
  o.tuning.grid = EHL_GRID_GRADED;
  rc = ehl_compute(&o, 1.0, 0.0, &r);
  o.tuning.n = 200;
  rcc = ehl_compute(&o, 1.0, 0.0, &c);
  ok(rc == EHL_SUCCESS && rcc == EHL_SUCCESS &&
         fabs(c.x_h_min.value - r.x_h_min.value) <= c.x_h_min.error &&
         fabs(c.x_p_max.value - r.x_p_max.value) <= c.x_p_max.error,
     "thin Lambda = 1, n = 200 on %d levels: x_h_min %.6f +- %.2g, x_p_max "
     "%.6f +- %.2g cover the default run's %.6f, %.6f", c.error_levels,
     c.x_h_min.value, c.x_h_min.error, c.x_p_max.value, c.x_p_max.error,
     r.x_h_min.value, r.x_p_max.value);
}

int main(void)
{
  near_dry_rounding();
  two_level_places();
  small_lambda();
  large_lambda();
  grid_order();
  balances();
  return tap_done();
}
