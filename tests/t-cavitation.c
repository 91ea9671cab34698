/* t-cavitation.c -- the Reynolds (Swift-Stieber) outlet of doc/model.md
 * sec. 8: the rigid limit against the classical solution for
 * h = h0 + x^2 (its constants computed here by GSL quadrature and root
 * finding), the complementarity at a solution (from the profile, by the
 * midpoint scheme's own fluxes), J*v with the cavity rows listed once per
 * point against the dense Jacobian, continuity with the Sommerfeld solution as
 * the cavity pressure grows, the observed order of A, h0 and the
 * rupture point on nested graded grids (plain, and with the rupture pinned
 * on a node of every level, and ehl_convergence_study's pinned levels), the
 * default-tolerance run and its bars against
 * a finer-grid reference, and the near-dry contact (h0 set by the inlet,
 * h_min and its place moved by the outlet). */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_roots.h>

#include "ehl.h"
#include "jacobian.h"    /* ehl_dense_jacobian */
#include "solver_impl.h" /* ehl_solver_create_pinned, _pinned2 */
#include "jv_check.h"
#include "tap.h"

/* ---- the classical solution ------------------------------------------
 * h = h0 (1 + X^2), x = sqrt(h0) X.  Where the film is full h^3 p' =
 * Lambda (h - h_r), h_r = h(x_r), so p = Lambda h0^(-3/2) P(X) with
 * P(X) = Int_-inf^X (t^2 - X_r^2) / (1 + t^2)^3 dt; p(x_r) = 0 fixes X_r
 * (P(X_r) = 0), and the load Int p dx = Lambda / h0 K with, by parts,
 * K = Int_-inf^X_r t (X_r^2 - t^2) / (1 + t^2)^3 dt. */
typedef struct {
  double Xr;
  int moment; /* 0: P's integrand; 1: K's */
} rigid_params;

static double rigid_integrand(double t, void *data)
{
  const rigid_params *r = data;
  double d = 1 + t * t, f = (t * t - r->Xr * r->Xr) / (d * d * d);
  return r->moment ? -t * f : f;
}

static double rigid_integral(double Xr, int moment)
{
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  rigid_params r = {Xr, moment};
  gsl_function F = {rigid_integrand, &r};
  double v = NAN, err;
  if (w && gsl_integration_qagil(&F, Xr, 1e-14, 1e-12, 200, w, &v, &err))
    v = NAN;
  gsl_integration_workspace_free(w);
  return v;
}

static double rupture_condition(double Xr, void *data)
{
  (void)data;
  return rigid_integral(Xr, 0);
}

/* X_r by Brent on [0.1, 1] (P(0.1) < 0 < P(1)), then K */
static void rigid_constants(double *Xr, double *K)
{
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_function F = {rupture_condition, NULL};
  int status = GSL_CONTINUE;
  *Xr = NAN;
  if (s && gsl_root_fsolver_set(s, &F, 0.1, 1.0) == GSL_SUCCESS)
    for (int it = 0; it < 100 && status == GSL_CONTINUE; it++) {
      gsl_root_fsolver_iterate(s);
      status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s),
                                      gsl_root_fsolver_x_upper(s), 0, 1e-15);
      *Xr = gsl_root_fsolver_root(s);
    }
  gsl_root_fsolver_free(s);
  *K = rigid_integral(*Xr, 1);
}

/* ---- solves ------------------------------------------------------------ */

static void cavitation_options(ehl_options *o, ehl_substrate sub, double P)
{
  ehl_options_default(o);
  o->problem.substrate = sub;
  o->tuning.grid = EHL_GRID_GRADED;
  o->problem.cavitation = EHL_CAVITATION_REYNOLDS;
  o->problem.cavity_pressure = P;
}

/* The rigid limit's two numbers at Lambda, relative to their limits:
 * h0 / Lambda (-> K / load) and x_r / sqrt(h0) (-> X_r), with relative
 * bars.  0 or the status. */
typedef struct {
  double h, x, bar_h, bar_x;
} rigid_point;

static int rigid_point_at(ehl_substrate sub, double Lambda, double tol,
                          rigid_point *pt)
{
  ehl_options o;
  ehl_result r;
  double sq;
  int rc;
  cavitation_options(&o, sub, 0.0);
  o.driver.tol = tol;
  rc = ehl_compute(&o, Lambda, 0.0, &r);
  ok(rc == EHL_SUCCESS || (rc == EHL_EACCURACY && r.converged),
     "%s Lambda = %g with cavitation, tol %g: status %d %s", sub == EHL_THICK
     ? "thick" : "thin", Lambda, tol, rc, r.message);
  sq = sqrt(r.h0.value);
  pt->h = r.h0.value / Lambda;
  pt->x = r.x_rupture.value / sq;
  pt->bar_h = r.h0.error / r.h0.value;
  pt->bar_x = r.x_rupture.error / r.x_rupture.value + 0.5 * pt->bar_h;
  ok(isinf(r.cavitated_length.value) && r.cavitated_length.value > 0 &&
         !(r.cavitated_length.error < INFINITY) && r.x_rupture.value < r.x_max,
     "P = 0: the cavity runs from x_rupture past x_max, never closing "
     "(length %g, bar %g)", r.cavitated_length.value,
     r.cavitated_length.error);
  return rc;
}

/* v(Lambda) = v_inf (1 + C Lambda^-q + O(Lambda^-2q)): from v at Lambda
 * and 10 Lambda, the observed q and the extrapolated v_inf against the
 * limit, within the bars carried through the extrapolation plus a fifth of
 * its correction (the next term, Lambda^-q smaller again: 10% at q = 1). */
static void approach(const char *what, double v4, double b4, double v5,
                     double b5, double want, double q)
{
  double r = pow(10.0, q), d4 = fabs(v4 / want - 1), d5 = fabs(v5 / want - 1);
  double vinf = v5 + (v5 - v4) / (r - 1);
  double tol = (b5 * r + b4) / (r - 1) + 0.2 * fabs(v5 - v4) / (r - 1) / want;
  double qobs = log10(d4 / d5);
  if (!(d5 > 10 * b5)) /* the thin x_rupture's bars, 2e-4 and 5e-5 */
    diag("%s: deviation %.2e -> %.2e (observed order %.2f, theory %.1f) "
         "within the bars %.1e, %.1e: the order is not asserted", what, d4,
         d5, qobs, q, b4, b5);
  else
    ok(fabs(qobs - q) <= 0.15,
     "%s: deviation %.2e -> %.2e from 1e4 to 1e5, observed order %.2f (the "
     "deformation's %.1f +- 0.15; bars %.1e, %.1e)", what, d4, d5, qobs, q,
     b4, b5);
  is_rel(vinf, want, tol, "%s: extrapolated in Lambda vs the classical limit",
         what);
}

static void test_rigid_limit(void)
{
  double Xr, K;
  rigid_point a, b;
  rigid_constants(&Xr, &K);
  /* the seven digits: an independent check of the quadrature */
  is_abs(Xr, 0.4751299, 5e-8, "X_r from P(X_r) = 0 (GSL Brent, QAGIL)");
  is_abs(K, 0.2039570, 5e-8, "K = Int t (X_r^2 - t^2) / (1 + t^2)^3");
  is_abs(2 * K / M_PI, 0.1298431, 5e-8, "thick h0 / Lambda -> 2K/pi");
  /* thick: p ~ Lambda^(-1/2) over a width Lambda^(1/2) deflects the film
   * by O(1) against h0 ~ Lambda: the deviation falls like 1/Lambda */
  rigid_point_at(EHL_THICK, 1e4, 1e-6, &a);
  rigid_point_at(EHL_THICK, 1e5, 1e-6, &b);
  approach("thick h0/Lambda", a.h, a.bar_h, b.h, b.bar_h, 2 * K / M_PI, 1.0);
  approach("thick x_r/sqrt(h0)", a.x, a.bar_x, b.x, b.bar_x, Xr, 1.0);
  /* thin: the deflection is p itself, Lambda^(-1/2) against h0 ~ Lambda:
   * Lambda^(-3/2) (tol 1e-8, so that the bars stay below it at 1e5) */
  rigid_point_at(EHL_THIN, 1e4, 1e-8, &a);
  rigid_point_at(EHL_THIN, 1e5, 1e-8, &b);
  approach("thin h0/Lambda", a.h, a.bar_h, b.h, b.bar_h, 3 * K / 4, 1.5);
  approach("thin x_r/sqrt(h0)", a.x, a.bar_x, b.x, b.bar_x, Xr, 1.5);
}

/* ---- complementarity at a solution ---------------------------------- */

/* One graded solve at Lambda on n intervals; the solver, or NULL. */
static ehl_solver *solve_fixed(ehl_substrate sub, double Lambda, double P,
                               int cav, size_t n, ehl_result *r)
{
  ehl_options o;
  ehl_solver *s = NULL;
  cavitation_options(&o, sub, P);
  if (!cav)
    o.problem.cavitation = EHL_CAVITATION_NONE;
  o.tuning.n = n;
  if (ehl_solver_create(&o, Lambda, &s) != EHL_SUCCESS)
    return NULL;
  if (ehl_solve_continuation(s, Lambda, 0.0, r) != EHL_SUCCESS) {
    ehl_solver_free(s);
    return NULL;
  }
  return s;
}

/* From the profile alone: the midpoint scheme's face fluxes Q = hm^3 p' -
 * Lambda hm, the rows F_i = (Q_i - Q_{i-1}) / (Lambda w_i), each row's
 * flux scale (|terms| of its two faces) and D_i = -dF_i/dp_i. */
static void complementarity(ehl_substrate sub, double Lambda, double P)
{
  ehl_result r;
  ehl_options o;
  ehl_solver *s = solve_fixed(sub, Lambda, P, 1, 800, &r);
  const char *name = sub == EHL_THICK ? "thick" : "thin";
  size_t n, cavity = 0;
  double *x, *p, *h, worst_full = 0, worst_comp = 0, worst_sign = -INFINITY,
                     worst_bound = INFINITY, rtol;
  ok(s != NULL, "%s Lambda = %g, P = %g, n = 800: converges", name, Lambda, P);
  if (!s)
    return;
  ehl_options_default(&o);
  rtol = o.tuning.rtol;
  n = ehl_solver_size(s);
  x = malloc(3 * n * sizeof *x);
  p = x + n;
  h = x + 2 * n;
  ehl_solver_profile(s, x, p, h, NULL);
  for (size_t i = 1; i + 1 < n; i++) {
    double dl = x[i] - x[i - 1], dr = x[i + 1] - x[i], w = 0.5 * (dl + dr);
    double hl = 0.5 * (h[i - 1] + h[i]), hr = 0.5 * (h[i] + h[i + 1]);
    double pl = hl * hl * hl * (p[i] - p[i - 1]) / dl,
           pr = hr * hr * hr * (p[i + 1] - p[i]) / dr;
    double F = ((pr - Lambda * hr) - (pl - Lambda * hl)) / (Lambda * w);
    double mag = (fabs(pl) + fabs(pr) + Lambda * (hl + hr)) / (Lambda * w);
    double D = (hl * hl * hl / dl + hr * hr * hr / dr) / (Lambda * w);
    double a = D * (p[i] + P) / mag, b = -F / mag; /* both relative */
    worst_bound = fmin(worst_bound, a);
    worst_comp = fmax(worst_comp, fabs(fmin(a, b)));
    if (a > 10 * rtol) { /* p above -P: the film is full */
      worst_full = fmax(worst_full, fabs(b));
    } else {
      cavity++;
      worst_sign = fmax(worst_sign, -b); /* F <= 0 in the cavity */
    }
  }
  free(x);
  ehl_solver_free(s);
  diag("%s Lambda = %g, P = %g: %zu cavitated nodes of %zu, x_rupture %.9g",
       name, Lambda, P, cavity, n, r.x_rupture.value);
  ok(cavity > 0, "%s Lambda = %g, P = %g: the film ruptures (%zu nodes)",
     name, Lambda, P, cavity);
  ok(worst_bound >= -rtol,
     "%s: D (p + P) / scale >= -rtol everywhere: min %.2e", name,
     worst_bound);
  ok(worst_comp <= rtol, "%s: complementarity |min(D (p+P), -F)| / scale "
     "<= rtol %.0e: %.2e", name, rtol, worst_comp);
  ok(worst_full <= rtol, "%s: Reynolds rows where p > -P: |F| / scale "
     "%.2e <= rtol", name, worst_full);
  ok(worst_sign < 0, "%s: in the cavity F < 0 (a diverging gap's Couette "
     "flux grows): max F / scale %.2e", name, worst_sign);
}

/* ---- J*v at one point: the cavity rows listed once -------------------- */

static double randu(unsigned *state)
{
  *state = *state * 1103515245u + 12345u;
  return ((*state >> 8) & 0xffffff) / (double)0x1000000 - 0.5;
}

/* ehl_jtimes lists the rows in the cavity branch once per point (hj_valid
 * = 2) and reuses them in every product there.  Each product, the first
 * (which makes the list) and two after it, against the dense Jacobian's
 * rows times v (ehl_dense_jacobian, whose cavity rows come from
 * ehl_row_derivatives): sums of n + 1 products, within 2 (n + 1) eps
 * (|J| |v|)_i.  Then at a second point, the pressure moved by 1e-3 of its
 * maximum so that rows change branch, once the point's change has cleared
 * the list (as KINSOL's new_u does): a stale list would keep the first
 * point's rows. */
static void jtimes_cavity_rows(ehl_substrate sub, double Lambda)
{
  ehl_result r;
  ehl_solver *s = solve_fixed(sub, Lambda, 0.0, 1, 800, &r);
  const char *name = sub == EHL_THICK ? "thick" : "thin";
  size_t n, M, rows[2] = {0, 0};
  unsigned seed = 1931;
  double *J, *u, *v, *Jv, pmax = 0.0;
  ok(s != NULL, "%s Lambda = %g, n = 800: converges (J*v's cavity rows)",
     name, Lambda);
  if (!s)
    return;
  n = ehl_solver_size(s);
  M = n + 1;
  J = malloc(M * M * sizeof *J);
  u = malloc(3 * M * sizeof *u);
  v = u + M;
  Jv = u + 2 * M;
  memcpy(u, ehl_solver_state(s), M * sizeof *u);
  for (size_t i = 0; i < n; i++)
    pmax = fmax(pmax, fabs(u[i]));
  for (int pt = 0; pt < 2; pt++) {
    double worst = 0.0;
    int listed = 0;
    if (pt == 1)
      for (size_t i = 1; i + 1 < n; i++)
        u[i] += 1e-3 * pmax * randu(&seed);
    ehl_dense_jacobian(s, u, J);
    s->hj_valid = 0; /* a new point */
    for (int k = 0; k < 3; k++) {
      for (size_t i = 0; i < M; i++)
        v[i] = randu(&seed);
      ehl_jtimes(s, u, v, Jv);
      if (k == 0)
        listed = s->hj_valid == 2;
      worst = fmax(worst, jv_error_eps(M, J, v, Jv));
    }
    rows[pt] = s->cav_rows;
    ok(listed && rows[pt] > 0 && worst <= 2.0 * (double)M,
       "%s Lambda = %g, %s point: 3 products with the %zu cavity rows listed "
       "once = the dense J's rows times v to %.1f eps (|J||v|)_i <= 2 (n+1) "
       "eps", name, Lambda, pt ? "a moved" : "the solution's", rows[pt],
       worst);
  }
  ok(rows[1] != rows[0], "%s: the moved point lists its own cavity rows "
     "(%zu, the solution's %zu)", name, rows[1], rows[0]);
  free(J);
  free(u);
  ehl_solver_free(s);
}

/* ---- continuity: a large P is Sommerfeld ----------------------------- */

static void continuity(ehl_substrate sub, double Lambda)
{
  ehl_result rc, rs;
  ehl_solver *c = solve_fixed(sub, Lambda, 1e6, 1, 800, &rc);
  ehl_solver *s = solve_fixed(sub, Lambda, 0.0, 0, 800, &rs);
  const char *name = sub == EHL_THICK ? "thick" : "thin";
  double diff = INFINITY, cmin = INFINITY;
  if (c && s && ehl_solver_size(c) == ehl_solver_size(s)) {
    size_t n = ehl_solver_size(c);
    double *pc = malloc(2 * n * sizeof *pc), *ps = pc + n;
    ehl_solver_profile(c, NULL, pc, NULL, NULL);
    ehl_solver_profile(s, NULL, ps, NULL, NULL);
    diff = fabs(rc.c.value - rs.c.value);
    for (size_t i = 0; i < n; i++) {
      diff = fmax(diff, fabs(pc[i] - ps[i]));
      cmin = fmin(cmin, ps[i]);
    }
    free(pc);
  }
  /* every row takes its full-film branch, F_i itself: the same iterates */
  ok(diff == 0, "%s Lambda = %g: P = 1e6 (min Sommerfeld p %.3g) equals "
     "the Sommerfeld solve bit for bit: max |dp|, |dc| = %.1e", name, Lambda,
     cmin, diff);
  ok(isnan(rs.x_rupture.value) && isnan(rs.cavitated_length.value) &&
         isnan(rc.x_rupture.value) && rc.cavitated_length.value == 0,
     "%s: no cavitation: x_rupture, cavitated_length NAN; P = 1e6: no "
     "rupture, length 0", name);
  ehl_solver_free(c);
  ehl_solver_free(s);
}

/* ---- grid convergence --------------------------------------------- */

static void convergence(ehl_substrate sub, double Lambda)
{
  const char *name = sub == EHL_THICK ? "thick" : "thin";
  size_t N[4] = {400, 800, 1600, 3200};
  double A[4], h0[4], xr[4], oA, oh, ox;
  int good = 1;
  for (int k = 0; k < 4; k++) {
    ehl_result r;
    ehl_solver *s = solve_fixed(sub, Lambda, 0.0, 1, N[k], &r);
    good = good && s;
    A[k] = s ? r.A.value : NAN;
    h0[k] = s ? r.h0.value : NAN;
    xr[k] = s ? r.x_rupture.value : NAN;
    ehl_solver_free(s);
  }
  ok(good, "%s Lambda = %g: graded n = 400 .. 3200 converge", name, Lambda);
  oA = log2((A[1] - A[2]) / (A[2] - A[3]));
  oh = log2((h0[1] - h0[2]) / (h0[2] - h0[3]));
  ox = log2(fabs((xr[1] - xr[2]) / (xr[2] - xr[3])));
  diag("%s Lambda = %g: A %.12g %.12g %.12g %.12g", name, Lambda, A[0], A[1],
       A[2], A[3]);
  diag("%s Lambda = %g: x_rupture %.12g %.12g %.12g %.12g, observed order "
       "%.2f (n = 800, 1600, 3200; %.2f from 400)", name, Lambda, xr[0], xr[1],
       xr[2], xr[3], ox, log2(fabs((xr[0] - xr[1]) / (xr[1] - xr[2]))));
  /* the window of the estimator's asymptotic range (estimate.c) */
  /* A's differences change sign from grid to grid: its O(dx^2) error has
   * a coefficient that depends on where the rupture falls in its cell */
  diag("%s Lambda = %g: observed order of A %.2f (not asserted: the "
       "rupture's phase in its cell)", name, Lambda, oA);
  ok(oh > 1.6 && oh < 2.6, "%s Lambda = %g: observed order of h0 %.2f in "
     "(1.6, 2.6)", name, Lambda, oh);
}

/* ehl_convergence_study with a cavity: its levels pinned at the finest
 * plain level's rupture (and reformation), the orders of c, A and B from
 * n = 800, 1600, 3200 those of a second-order scheme (on plain levels,
 * thick Lambda = 1, the orders of A from 800 were 0.92, 2.96, 3.84, of c
 * 1.65, 2.35, 1.91; P = 0.1: A -1.36, 2.26, 2.97, c 1.54, 2.79, 1.47) */
static void study_orders(ehl_substrate sub, double Lambda, double P)
{
  const char *name = sub == EHL_THICK ? "thick" : "thin";
  const char *names[3] = {"c", "A", "B"};
  ehl_options o;
  ehl_result rows[5];
  int rc;
  cavitation_options(&o, sub, P);
  rc = ehl_convergence_study(&o, Lambda, 0.0, 200, 5, rows);
  for (int q = 0; q < 3; q++) {
    double v[3], order;
    for (int j = 0; j < 3; j++) {
      const ehl_result *r = &rows[2 + j];
      v[j] = q == 0 ? r->c.value : q == 1 ? r->A.value : r->B.value;
    }
    order = log2((v[1] - v[0]) / (v[2] - v[1]));
    ok(rc == EHL_SUCCESS && isfinite(order) && order > 1.8 && order < 2.3,
       "%s Lambda = %g, P = %g: convergence study, %s on n = 800, 1600, "
       "3200: %.12g, %.12g, %.12g, observed order %.3f in (1.8, 2.3)", name,
       Lambda, P, names[q], v[0], v[1], v[2], order);
  }
}

/* ---- refusals ------------------------------------------------------- */

static void refusals(void)
{
  const struct {
    ehl_grid grid;
    ehl_cavitation cav;
    double P;
    const char *want;
  } bad[] = {
      {EHL_GRID_UNIFORM, EHL_CAVITATION_REYNOLDS, 0.0, "EHL_GRID_GRADED"},
      {EHL_GRID_CLUSTERED, EHL_CAVITATION_REYNOLDS, 0.0, "EHL_GRID_GRADED"},
      {EHL_GRID_GRADED, EHL_CAVITATION_REYNOLDS, -1.0, "cavity_pressure"},
      {EHL_GRID_GRADED, EHL_CAVITATION_REYNOLDS, NAN, "cavity_pressure"},
      {EHL_GRID_GRADED, EHL_CAVITATION_NONE, 0.5, "needs cavitation"},
      {EHL_GRID_GRADED, (ehl_cavitation)7, 0.0, "ehl_cavitation"},
  };
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
    ehl_options o;
    ehl_result r;
    ehl_solver *s = NULL;
    int rc;
    cavitation_options(&o, EHL_THICK, bad[k].P);
    o.tuning.grid = bad[k].grid;
    o.problem.cavitation = bad[k].cav;
    o.tuning.n = 256;
    rc = ehl_compute(&o, 1.0, 0.0, &r);
    ok(rc == EHL_EINVAL && strstr(r.message, bad[k].want) &&
           ehl_solver_create(&o, 1.0, &s) == EHL_EINVAL && !s,
       "refused (ehl_compute and ehl_solver_create: EHL_EINVAL): %s",
       r.message);
  }
}

/* Near dry (thick, P = 0, graded n = 1600 for both outlets, so that
 * the two share their grid): h0 is the inlet's, and the outlet moves it
 * little: |h0_cav / h0 - 1| = 4.6e-3 at Lambda = 0.1, 8.6e-4, 1.6e-4 at
 * 1e-3, 2.8e-5 +- 1.4e-7 at 1e-4 (~5.6x per decade), and at 1e-6 zero
 * within the bars (2.9e-7 +- 2.1e-6); each step shrinks it beyond both
 * bars, or it is within its bar.
 * h_min is not the inlet's: with the Reynolds outlet the constriction is
 * shallower by 5 % (h_min_cav / h_min = 1.0596 at 0.1, 1.0503 at 1e-6;
 * the constants H_min_cavitating / H_min = 1.0503) and it sits before the
 * dry edge (x_h_min = 0.9466 at 0.1, 0.99961 at 1e-6) where the
 * Sommerfeld film's is after it (1.0651, 1.00091): both apart beyond
 * both bars.  (So --constants has H_min_cavitating and no
 * H_star_cavitating: the cavitating h0's limit is H_star within bars.) */
/* ---- the rupture pinned on a node ---------------------------------- */

/* Graded solves on n = 400 .. 3200 whose map puts the rupture of an
 * unpinned n = 1600 solve on a node of every level (estimate.c's
 * pin_rupture pins its own levels so): the error is regular again, and the
 * observed orders of A and x_rupture from both triples are near 2, where
 * the plain grids' differences turn sign (convergence above).  With P > 0
 * the cavity closes in the domain and its reformation x_r +
 * cavitated_length is pinned as well (two bends of the map): then the
 * cavitated length converges at order 2 too, where with the rupture
 * pinned alone A's differences still turn sign (thin Lambda = 1, P = 0.1:
 * ratios -10.1, -1.4, 4.2, -6.2 on 200 .. 12800). */
static void pinned_order(ehl_substrate sub, double Lambda, double P)
{
  const char *name = sub == EHL_THICK ? "thick" : "thin";
  size_t N[4] = {400, 800, 1600, 3200};
  double A[4], xr[4], cl[4], pin, pin2;
  ehl_result r;
  ehl_solver *s = solve_fixed(sub, Lambda, P, 1, 1600, &r), *prev = NULL;
  int good = s != NULL && isfinite(r.x_rupture.value) &&
             (P == 0 || isfinite(r.cavitated_length.value));
  pin = good ? r.x_rupture.value : NAN;
  pin2 = good && P > 0 ? r.x_rupture.value + r.cavitated_length.value : NAN;
  ehl_solver_free(s);
  for (int k = 0; k < 4 && good; k++) {
    ehl_options o;
    cavitation_options(&o, sub, P);
    o.tuning.n = N[k];
    o.driver.max_n = N[3];
    good = (P > 0 ? ehl_solver_create_pinned2(&o, Lambda, 0, pin, pin2, N[0],
                                              &s)
                  : ehl_solver_create_pinned(&o, Lambda, 0, pin, N[0], &s)) ==
           EHL_SUCCESS;
    if (good)
      good = (prev ? ehl_solver_guess_from(s, prev) == EHL_SUCCESS &&
                         ehl_solve(s, Lambda, 0.0, &r) == EHL_SUCCESS
                   : ehl_solve_continuation(s, Lambda, 0.0, &r) ==
                         EHL_SUCCESS) &&
             isfinite(r.x_rupture.value);
    if (good && k == 0) {
      /* the pinned node: pin itself on the map of N[0] */
      size_t n = ehl_solver_size(s);
      double *x = malloc(n * sizeof *x), best = INFINITY, best2 = INFINITY;
      ehl_solver_profile(s, x, NULL, NULL, NULL);
      for (size_t i = 0; i < n; i++) {
        best = fmin(best, fabs(x[i] - pin));
        best2 = fmin(best2, fabs(x[i] - pin2));
      }
      free(x);
      ok(best <= 1e-12 * fabs(pin),
         "%s Lambda = %g, P = %g: a node of the pinned n = %zu at the pin "
         "%.12g (off by %.1e)", name, Lambda, P, N[0], pin, best);
      if (P > 0)
        ok(best2 <= 1e-12 * fabs(pin2),
           "%s Lambda = %g, P = %g: a node of the pinned n = %zu at the "
           "reformation's pin %.12g (off by %.1e)", name, Lambda, P, N[0],
           pin2, best2);
    }
    A[k] = good ? r.A.value : NAN;
    xr[k] = good ? r.x_rupture.value : NAN;
    cl[k] = good ? r.cavitated_length.value : NAN;
    ehl_solver_free(prev);
    prev = s;
  }
  ehl_solver_free(prev);
  ok(good, "%s Lambda = %g, P = %g: pinned graded n = 400 .. 3200 converge",
     name, Lambda, P);
  if (!good)
    return;
  for (int k = 0; k < 2; k++) {
    double oA = log2((A[k] - A[k + 1]) / (A[k + 1] - A[k + 2]));
    double ox = log2((xr[k] - xr[k + 1]) / (xr[k + 1] - xr[k + 2]));
    double oc = P > 0 ? log2((cl[k] - cl[k + 1]) / (cl[k + 1] - cl[k + 2]))
                      : NAN; /* P = 0: the cavity never closes */
    ok(oA > 1.85 && oA < 2.15 && ox > 1.85 && ox < 2.3 &&
           (P == 0 || (oc > 1.85 && oc < 2.3)),
       "%s Lambda = %g, P = %g, pinned n = %zu, %zu, %zu: observed order of "
       "A %.3f, of x_rupture %.3f, of the cavitated length %.3f (2 +- 0.15; "
       "the free boundaries +0.3: their dx^3 term)", name, Lambda, P, N[k],
       N[k + 1], N[k + 2], oA, ox, oc);
  }
}

/* The default run (tol 1e-6) meets tol on the graded grid's first n, its
 * levels pinned and extrapolated (four levels, an observed order near 2).
 * With P > 0 (a cavity closing in the domain, both free boundaries
 * pinned) within two doublings of it, n <= 6400 (before the reformation
 * was pinned: thick Lambda = 1, P = 0.1, exit 3 on n = 6400; thin Lambda =
 * 1, P = 0.1, n = 51200; with the pins found on N and 2N, thin Lambda = 3,
 * P = 0.3 refined to n = 409600 and failed). */
static void default_tol(ehl_substrate sub, double Lambda, double P)
{
  const char *name = sub == EHL_THICK ? "thick" : "thin";
  ehl_options o;
  ehl_result r;
  int rc;
  double worst;
  cavitation_options(&o, sub, P);
  rc = ehl_compute(&o, Lambda, 0.0, &r);
  worst = fmax(r.c.error / fmax(fabs(r.c.value), 1.0),
               fmax(r.A.error / fabs(r.A.value), r.B.error / fabs(r.B.value)));
  ok(rc == EHL_SUCCESS && r.converged && worst <= o.driver.tol &&
         r.error_levels == 4 && r.observed_order > 1.8 &&
         r.observed_order < 2.4 && isfinite(r.x_rupture.value) &&
         (P == 0 || (isfinite(r.cavitated_length.value) && r.n <= 6400)),
     "%s Lambda = %g, P = %g, default tol %g: status %d (%s), worst relative "
     "bar %.2e, n = %zu, %d levels, observed order %.2f, x_rupture %.10g +- "
     "%.1e, cavitated length %.10g +- %.1e", name, Lambda, P, o.driver.tol,
     rc, r.message, worst, r.n, r.error_levels, r.observed_order,
     r.x_rupture.value, r.x_rupture.error, r.cavitated_length.value,
     r.cavitated_length.error);
}

/* Every bar of the default run covers its distance from a reference on
 * the same domain (so the distance is discretization alone) whose grid is
 * n_ref (4x to 16x finer: its own bar at most a third of the run's, or the
 * quantity is only reported). */
static void bar_coverage(ehl_substrate sub, double Lambda, size_t n_ref,
                         double P)
{
  static const struct {
    const char *name;
    size_t off;
  } q[] = {{"c", offsetof(ehl_result, c)},
           {"A", offsetof(ehl_result, A)},
           {"B", offsetof(ehl_result, B)},
           {"E", offsetof(ehl_result, E)},
           {"h_min", offsetof(ehl_result, h_min)},
           {"x_h_min", offsetof(ehl_result, x_h_min)},
           {"h0", offsetof(ehl_result, h0)},
           {"p_max", offsetof(ehl_result, p_max)},
           {"x_p_max", offsetof(ehl_result, x_p_max)},
           {"inlet_width", offsetof(ehl_result, inlet_width)},
           {"x_rupture", offsetof(ehl_result, x_rupture)},
           {"cavitated_length", offsetof(ehl_result, cavitated_length)},
           {"Omega", offsetof(ehl_result, Omega)},
           {"lambda", offsetof(ehl_result, lambda)},
           {"D", offsetof(ehl_result, D)}};
  const char *name = sub == EHL_THICK ? "thick" : "thin";
  ehl_options o;
  ehl_result e, r;
  int rce, rcr, checked = 0, covered = 0;
  double worst = 0;
  cavitation_options(&o, sub, P);
  rce = ehl_compute(&o, Lambda, 0.3, &e);
  o.tuning.n = n_ref;
  rcr = ehl_compute(&o, Lambda, 0.3, &r);
  if (!ok(rce == EHL_SUCCESS && rcr == EHL_SUCCESS && r.x_max == e.x_max,
          "%s Lambda = %g, P = %g, T = 0.3: the default run (n = %zu) and "
          "the reference n = %zu on one domain: %d, %d", name, Lambda, P, e.n,
          n_ref, rce, rcr))
    return;
  for (size_t k = 0; k < sizeof q / sizeof *q; k++) {
    const ehl_estimate *a = (const ehl_estimate *)((const char *)&e + q[k].off);
    const ehl_estimate *b = (const ehl_estimate *)((const char *)&r + q[k].off);
    double d = fabs(a->value - b->value);
    if (isinf(a->value) && a->value == b->value) { /* an unbounded cavity */
      checked++;
      covered++;
      continue;
    }
    if (!(b->discretization <= a->discretization / 3)) {
      diag("%s Lambda = %g: %s %.12g +- %.1e, reference %.12g +- %.1e: "
           "the reference is not finer, not checked", name, Lambda, q[k].name,
           a->value, a->error, b->value, b->discretization);
      continue;
    }
    checked++;
    covered += d <= a->error;
    worst = fmax(worst, d / a->error);
    if (d > a->error || d > 0.5 * a->error)
      diag("%s Lambda = %g: %s %.12g +- %.2e against %.12g: %.2e (%.2f "
           "of the bar)", name, Lambda, q[k].name, a->value, a->error,
           b->value, d, d / a->error);
  }
  ok(checked >= 12 && covered == checked,
     "%s Lambda = %g, P = %g: %d of %d bars cover the reference on n = %zu "
     "(worst %.2f of its bar)", name, Lambda, P, covered, checked, n_ref,
     worst);
}

static void near_dry(void)
{
  static const double Lambda[] = {1e-1, 1e-2, 1e-3, 1e-4, 1e-6};
  const size_t m = sizeof Lambda / sizeof Lambda[0];
  double prev_d = NAN, prev_b = NAN;
  for (size_t k = 0; k < m; k++) {
    ehl_options o;
    ehl_result s, c;
    int rs, rc;
    double d, b;
    cavitation_options(&o, EHL_THICK, 0.0);
    o.tuning.n = 1600;
    rc = ehl_compute(&o, Lambda[k], 0.0, &c);
    o.problem.cavitation = EHL_CAVITATION_NONE;
    rs = ehl_compute(&o, Lambda[k], 0.0, &s);
    if (rs != EHL_SUCCESS || rc != EHL_SUCCESS || !s.converged ||
        !c.converged) {
      ok(0, "near dry Lambda = %g: solves (%s, %s)", Lambda[k],
         ehl_strerror(rs), ehl_strerror(rc));
      continue;
    }
    d = fabs(c.h0.value / s.h0.value - 1);
    b = c.h0.error / c.h0.value + s.h0.error / s.h0.value;
    ok(d <= 5e-3, "near dry Lambda = %g: |h0_cav/h0 - 1| = %.3g +- %.2g <= "
       "5e-3 (h0 %.10g, Sommerfeld %.10g: the inlet sets it)", Lambda[k], d,
       b, c.h0.value, s.h0.value);
    if (k > 0)
      ok(d + b < prev_d - prev_b || d <= b,
         "  Lambda %g -> %g: |h0_cav/h0 - 1| %.3g -> %.3g %s (bars %.2g, "
         "%.2g)", Lambda[k - 1], Lambda[k], prev_d, d,
         d + b < prev_d - prev_b ? "shrinks beyond both bars"
         : d <= b                ? "is zero within its bar"
                                 : "neither shrinks nor is within its bar",
         prev_b, b);
    prev_d = d;
    prev_b = b;
    ok(c.h_min.value - s.h_min.value > c.h_min.error + s.h_min.error &&
           c.h_min.value / s.h_min.value - 1 > 0.04,
       "  h_min_cav %.8g +- %.2g against Sommerfeld %.8g +- %.2g: ratio %.6f, "
       "more than 4 %% above beyond both bars", c.h_min.value,
       c.h_min.error, s.h_min.value, s.h_min.error,
       c.h_min.value / s.h_min.value);
    ok(c.x_h_min.value + c.x_h_min.error < 1 &&
           1 < s.x_h_min.value - s.x_h_min.error,
       "  x_h_min_cav %.6f +- %.2g before the dry edge, Sommerfeld %.6f +- "
       "%.2g after it", c.x_h_min.value, c.x_h_min.error, s.x_h_min.value,
       s.x_h_min.error);
  }
}

int main(void)
{
  gsl_set_error_handler_off(); /* the statuses are checked */
  refusals();
  test_rigid_limit();
  complementarity(EHL_THICK, 1.0, 0.0);
  complementarity(EHL_THICK, 10.0, 0.05);
  complementarity(EHL_THIN, 1.0, 0.0);
  jtimes_cavity_rows(EHL_THICK, 1.0);
  jtimes_cavity_rows(EHL_THIN, 1.0);
  continuity(EHL_THICK, 1.0);
  continuity(EHL_THIN, 1.0);
  convergence(EHL_THICK, 1.0);
  convergence(EHL_THIN, 1.0);
  study_orders(EHL_THICK, 1.0, 0.0);
  study_orders(EHL_THICK, 1.0, 0.1);
  study_orders(EHL_THIN, 10.0, 0.0);
  pinned_order(EHL_THICK, 1e-3, 0.0);
  pinned_order(EHL_THIN, 1.0, 0.0);
  pinned_order(EHL_THICK, 1.0, 0.1);
  pinned_order(EHL_THIN, 1.0, 0.1);
  default_tol(EHL_THICK, 1e-3, 0.0);
  default_tol(EHL_THICK, 0.1, 0.0);
  default_tol(EHL_THIN, 1e-2, 0.0);
  default_tol(EHL_THICK, 1.0, 0.1);
  default_tol(EHL_THICK, 1e-3, 0.1);
  default_tol(EHL_THIN, 1.0, 0.1);
  default_tol(EHL_THIN, 3.0, 0.3);
  /* the cold start at 1e3 misses that cavity's film: started lower */
  default_tol(EHL_THICK, 1e4, 0.1);
  bar_coverage(EHL_THICK, 1.0, 6400, 0.0);
  bar_coverage(EHL_THIN, 1.0, 25600, 0.0);
  bar_coverage(EHL_THICK, 1.0, 6400, 0.1);
  bar_coverage(EHL_THIN, 1.0, 25600, 0.1);
  bar_coverage(EHL_THICK, 1e4, 6400, 0.1);
  near_dry();
  return tap_done();
}
