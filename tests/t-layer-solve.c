/* t-layer-solve.c -- full solves on the elastic layer (EHL_LAYER, issue
 * 18) against its two limits, each deviation shrinking into its limit:
 *
 *  (a) thick layers against the half-space: D = 100 and 10 (nu = 0.3) at
 *      Lambda = 0.01, h_min, h0, A and B within 1e-3 relative at D = 100,
 *      and closer at 100 than at 10 (c is no test: it grows like ln D);
 *  (b) thin layers against the Winkler coating through the reduction of
 *      doc/model.md sec. 7: x = alpha X, h = alpha^2 H, c = alpha^2 C,
 *      p = (alpha^2 / s) P, alpha^3 = 3 pi s / 8, Lambda_thin = Lambda s /
 *      alpha^5, so that A = (alpha^4 / s) A_thin and B = (alpha^4 / s)
 *      B_thin: D = 1e-3 and 1e-2 (nu = 0.3) at Lambda_thin = 1, c and h_min
 *      within 1e-3 at D = 1e-3 and closer there than at 1e-2;
 *  (c) the options the layer refuses: no thickness, nu outside [0, 1/2];
 *  (d) the uniform and clustered grids (the FFT) against the graded one;
 *  (e) the incompressible and the nearly incompressible thin layer (nu =
 *      1/2 and 0.49, D = 1e-3, Lambda = 1): grid convergence of order 2 on
 *      the graded grid (its pressure piecewise quadratic: with hats the
 *      kernel's D^3 p'' saw the kinks; at nu = 1/2 the orders were 2.8 to
 *      2.9 at n = 800 .. 3200, at 0.49 c's 0.05, 2.2 and 4.1 from 400 to
 *      3200 and B's 2.9, 1.7, 1.0, the bars missing tol on 6400 nodes);
 *      and of a layer as thick as its contact (D = 1, nu = 0.3, Lambda =
 *      1e-3, the hats);
 *  (f) a folded branch (nu = 1/2, D = 1e-2): the branch continued down
 *      from Lambda = 0.1 turns near 1.158e-6, the near-dry branch turns
 *      near 1.93e-6; both exist at 1.5e-6, and the default run at 1e-6
 *      (below the first turn) meets tol, its bars covering a fixed n =
 *      8192 run (levels 1024 .. 8192, 2.6x finer than the default's); the
 *      default run at 1.5e-6 reports the second solution (other_branch),
 *      the near-dry branch found here, and those at 1e-6 (below the turn)
 *      and 1e-4 report none;
 *  (g) the incompressible thin layer in the rigid regime (nu = 1/2, D =
 *      1e-3, Lambda = 1e6: the pressure spans |x| ~ 1 to 10, the kernel's
 *      length is D): the default run meets tol, and its bars of c, A, B
 *      and h_min hold the limit of fixed n = 2048, 4096, 8192 (up to 1.28x
 *      finer than the run's), extrapolated both at order 2 and at the
 *      ratio r of their differences (r >= 2: monotone convergence). */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "ehl.h"
#include "layer.h"
#include "tap.h"

/* the default options of a bonded layer D, nu on the graded grid (the
 * command line's for one Lambda) */
static void graded_layer(ehl_options *o, double D, double nu)
{
  ehl_options_default(o);
  o->problem.substrate = EHL_LAYER;
  o->problem.thickness = D;
  o->problem.poisson = nu;
  o->tuning.grid = EHL_GRID_GRADED;
}

static int solve(ehl_substrate sub, double D, double nu, double Lambda,
                 ehl_result *r)
{
  ehl_options o;
  ehl_options_default(&o);
  o.problem.substrate = sub;
  o.tuning.grid = EHL_GRID_GRADED;
  o.tuning.n = 800;
  if (sub == EHL_LAYER) {
    o.problem.thickness = D;
    o.problem.poisson = nu;
  }
  memset(r, 0, sizeof *r);
  return ehl_compute(&o, Lambda, 0.0, r);
}

static double rel(double a, double b) { return fabs(a - b) / fabs(b); }

/* the largest relative deviation of h_min, h0, A, B from the reference */
static double deviation(const ehl_result *r, const ehl_result *ref)
{
  return fmax(fmax(rel(r->h_min.value, ref->h_min.value),
                   rel(r->h0.value, ref->h0.value)),
              fmax(rel(r->A.value, ref->A.value),
                   rel(r->B.value, ref->B.value)));
}

static void thick_limit(void)
{
  const double L = 0.01, D[2] = {100, 10};
  ehl_result ref, r[2];
  double dev[2];
  int rc = solve(EHL_THICK, 0, 0, L, &ref);
  for (int k = 0; k < 2; k++) {
    int rk = solve(EHL_LAYER, D[k], 0.3, L, &r[k]);
    dev[k] = rc == EHL_SUCCESS && rk == EHL_SUCCESS ? deviation(&r[k], &ref)
                                                     : NAN;
    diag("D = %g: h_min %.10g (half-space %.10g), h0 %.10g (%.10g), A "
         "%.10g (%.10g), B %.10g (%.10g), c %.8g (%.8g), b = %.8g, status "
         "%d, %.2f s", D[k], r[k].h_min.value, ref.h_min.value,
         r[k].h0.value, ref.h0.value, r[k].A.value, ref.A.value,
         r[k].B.value, ref.B.value, r[k].c.value, ref.c.value,
         r[k].contact_halfwidth, rk, r[k].wall_s);
  }
  ok(dev[0] <= 1e-3, "layer D = 100, nu = 0.3, Lambda = 0.01: h_min, h0, A, "
     "B within %.1e <= 1e-3 of the half-space's", dev[0]);
  ok(dev[0] < dev[1], "the deviation shrinks from D = 10 (%.1e) to 100 "
     "(%.1e)", dev[1], dev[0]);
}

static void thin_limit(void)
{
  const double D[2] = {1e-3, 1e-2}, nu = 0.3, L_thin = 1.0;
  ehl_result ref, map, r[2];
  double dev[2] = {NAN, NAN}, devAB = NAN;
  int rc = solve(EHL_THIN, 0, 0, L_thin, &ref);
  for (int k = 0; k < 2; k++) {
    double s = (1 - 2 * nu) * D[k] / ((1 - nu) * (1 - nu));
    double alpha = cbrt(3 * M_PI * s / 8), a2 = alpha * alpha;
    double Lambda = L_thin * pow(alpha, 5) / s, AB = a2 * a2 / s, s_lib, a_lib;
    int rk = solve(EHL_LAYER, D[k], nu, Lambda, &r[k]);
    if (rc == EHL_SUCCESS && rk == EHL_SUCCESS) {
      dev[k] = fmax(rel(r[k].c.value, a2 * ref.c.value),
                    rel(r[k].h_min.value, a2 * ref.h_min.value));
      if (k == 0)
        devAB = fmax(rel(r[k].A.value, AB * ref.A.value),
                     rel(r[k].B.value, AB * ref.B.value));
    }
    diag("D = %g: alpha = %.8g, Lambda = %.8g: c %.10g (alpha^2 C %.10g), "
         "h_min %.10g (%.10g), A %.10g (%.10g), B %.10g (%.10g), b = %.8g, "
         "status %d, %.2f s", D[k], alpha, Lambda, r[k].c.value,
         a2 * ref.c.value, r[k].h_min.value, a2 * ref.h_min.value,
         r[k].A.value, AB * ref.A.value, r[k].B.value, AB * ref.B.value,
         r[k].contact_halfwidth, rk, r[k].wall_s);
    if (k > 0)
      continue;
    /* the library's reduction: the same map of the same coating solve */
    {
      ehl_options o;
      ehl_options_default(&o);
      o.tuning.grid = EHL_GRID_GRADED;
      o.tuning.n = 800;
      o.problem.thickness = D[k];
      o.problem.poisson = nu;
      /* against the slope of T itself, 2 D T(t) / t at t = 1e-6 (T's cubic
       * term leaves 1e-12), on both bases */
      rk = ehl_layer_compliance(D[k], nu, EHL_BASE_BONDED, &s_lib, &a_lib);
      {
        double t = 1e-6, s_T = 2 * D[k] * ehl_layer_transfer(t, nu,
                                                             EHL_BASE_BONDED) / t;
        double s_slip, a_slip, s_Tslip =
            2 * D[k] * ehl_layer_transfer(t, nu, EHL_BASE_SLIP) / t;
        int rs = ehl_layer_compliance(D[k], nu, EHL_BASE_SLIP, &s_slip,
                                      &a_slip);
        ok(rk == EHL_SUCCESS && rs == EHL_SUCCESS && rel(s_lib, s_T) < 1e-9 &&
               rel(s_slip, s_Tslip) < 1e-9 &&
               rel(a_lib, cbrt(3 * M_PI * s_T / 8)) < 1e-9,
           "ehl_layer_compliance: s = %.12g bonded, %.12g slipping, against "
           "T's slope %.12g, %.12g; alpha = %.12g", s_lib, s_slip, s_T,
           s_Tslip, a_lib);
      }
      rk = ehl_layer_winkler_limit(&o, Lambda, 0.0, &map);
      /* its coating solve is at Lambda_thin = 1 to rounding, a solve of
       * its own: the two agree within their bars */
      ok(rk == EHL_SUCCESS &&
             fabs(map.c.value - a2 * ref.c.value) <=
                 map.c.error + a2 * ref.c.error &&
             fabs(map.h_min.value - a2 * ref.h_min.value) <=
                 map.h_min.error + a2 * ref.h_min.error &&
             fabs(map.A.value - AB * ref.A.value) <=
                 map.A.error + AB * ref.A.error &&
             fabs(map.Omega.value / Lambda - ref.Omega.value / L_thin) <=
                 map.Omega.error / Lambda + ref.Omega.error / L_thin &&
             rel(map.contact_halfwidth, alpha) < 1e-12,
         "ehl_layer_winkler_limit: the coating's c, h_min, A mapped, Omega / "
         "Lambda = %.12g kept (the coating's %.12g), within the bars",
         map.Omega.value / Lambda, ref.Omega.value / L_thin);
    }
  }
  ok(dev[0] <= 1e-3, "layer D = 1e-3, nu = 0.3 at Lambda_thin = 1: c and "
     "h_min within %.1e <= 1e-3 of the coating's, mapped", dev[0]);
  ok(devAB <= 1e-3, "and A, B = (alpha^4 / s) A_thin, B_thin within %.1e",
     devAB);
  ok(dev[0] < dev[1], "the deviation shrinks from D = 1e-2 (%.1e) to 1e-3 "
     "(%.1e)", dev[1], dev[0]);
}

static void refusals(void)
{
  ehl_options o;
  ehl_solver *s = NULL;
  ehl_options_default(&o);
  o.problem.substrate = EHL_LAYER;
  o.tuning.grid = EHL_GRID_GRADED;
  o.tuning.n = 200;
  ok(ehl_solver_create(&o, 0.1, &s) == EHL_EINVAL && !s,
     "layer without a thickness: EHL_EINVAL");
  o.problem.thickness = 1;
  o.problem.poisson = 0.6;
  ok(ehl_solver_create(&o, 0.1, &s) == EHL_EINVAL && !s,
     "layer with nu = 0.6: EHL_EINVAL");
}

/* the uniform and clustered grids (the FFT with the layer's Toeplitz
 * coefficients) against the graded one (its dense hat matrix): D = 1, nu =
 * 0.3, Lambda = 0.1, A and h_min within the sum of the bars */
static void grids_agree(void)
{
  const ehl_grid grids[3] = {EHL_GRID_GRADED, EHL_GRID_UNIFORM,
                             EHL_GRID_CLUSTERED};
  const char *names[3] = {"graded", "uniform", "clustered"};
  ehl_result r[3];
  int rc[3];
  for (int g = 0; g < 3; g++) {
    ehl_options o;
    ehl_options_default(&o);
    o.problem.substrate = EHL_LAYER;
    o.problem.thickness = 1;
    o.problem.poisson = 0.3;
    o.tuning.grid = grids[g];
    memset(&r[g], 0, sizeof r[g]);
    rc[g] = ehl_compute(&o, 0.1, 0.0, &r[g]);
  }
  for (int g = 1; g < 3; g++)
    ok(rc[0] == EHL_SUCCESS && rc[g] == EHL_SUCCESS &&
           fabs(r[g].A.value - r[0].A.value) <= r[g].A.error + r[0].A.error &&
           fabs(r[g].h_min.value - r[0].h_min.value) <=
               r[g].h_min.error + r[0].h_min.error,
       "layer D = 1, Lambda = 0.1 on the %s grid (%zu nodes): A = %.12g +- "
       "%.1e, h_min = %.10g +- %.1e, the graded grid's %.12g +- %.1e, "
       "%.10g +- %.1e", names[g], r[g].nodes, r[g].A.value, r[g].A.error,
       r[g].h_min.value, r[g].h_min.error, r[0].A.value, r[0].A.error,
       r[0].h_min.value, r[0].h_min.error);
}

/* the Reynolds outlet on a deep layer is the half-space's: D = 100, nu =
 * 0.3, Lambda = 1, P = 0, h0, h_min and the rupture point within 1e-3
 * (the deviation falls like D^-2: 4.5e-5 without cavitation at 1e-2) */
static void cavitating_deep_layer(void)
{
  ehl_result r[2];
  int rc[2];
  double dev = NAN;
  for (int k = 0; k < 2; k++) {
    ehl_options o;
    ehl_options_default(&o);
    o.tuning.grid = EHL_GRID_GRADED;
    o.tuning.n = 800;
    o.problem.cavitation = EHL_CAVITATION_REYNOLDS;
    if (k) {
      o.problem.substrate = EHL_LAYER;
      o.problem.thickness = 100;
      o.problem.poisson = 0.3;
    }
    memset(&r[k], 0, sizeof r[k]);
    rc[k] = ehl_compute(&o, 1.0, 0.0, &r[k]);
  }
  if (rc[0] == EHL_SUCCESS && rc[1] == EHL_SUCCESS)
    dev = fmax(fmax(rel(r[1].h0.value, r[0].h0.value),
                    rel(r[1].h_min.value, r[0].h_min.value)),
               rel(r[1].x_rupture.value, r[0].x_rupture.value));
  ok(dev <= 1e-3, "cavitating layer D = 100 at Lambda = 1: h0, h_min and "
     "x_rupture = %.8g within %.1e <= 1e-3 of the half-space's (%.8g)",
     r[1].x_rupture.value, dev, r[0].x_rupture.value);
}

/* The far field of a cavitating layer: one tail, the inlet's, whose load
 * lies beyond the domain and whose deflection a layer confines to a few D
 * around it.  D = 1, Lambda = 1, P = 0: the default run (X = 128) meets
 * tol 1e-6, and a domain 4x longer gives the same c, A, h0 within the
 * bars (taking the half-space's log deflection of the tail, the default
 * run's c was 3.5e-5 off and missed tol) */
static void cavitating_layer_domain(void)
{
  ehl_result r[2];
  int rc[2];
  for (int k = 0; k < 2; k++) {
    ehl_options o;
    ehl_options_default(&o);
    o.tuning.grid = EHL_GRID_GRADED;
    o.problem.cavitation = EHL_CAVITATION_REYNOLDS;
    o.problem.substrate = EHL_LAYER;
    o.problem.thickness = 1;
    o.problem.poisson = 0.3;
    o.problem.domain_factor = k ? 512 : 0;
    memset(&r[k], 0, sizeof r[k]);
    rc[k] = ehl_compute(&o, 1.0, 0.0, &r[k]);
  }
  ok(rc[0] == EHL_SUCCESS && r[1].x_max >= 4 * r[0].x_max &&
         fabs(r[0].c.value - r[1].c.value) <= r[0].c.error + r[1].c.error &&
         fabs(r[0].A.value - r[1].A.value) <= r[0].A.error + r[1].A.error &&
         fabs(r[0].h0.value - r[1].h0.value) <= r[0].h0.error + r[1].h0.error,
     "cavitating layer D = 1, Lambda = 1: status %d on [-%g, %g], c = "
     "%.10f +- %.1e; on [-%g, %g] (status %d) %.10f +- %.1e", rc[0],
     r[0].x_max, r[0].x_max, r[0].c.value, r[0].c.error, r[1].x_max,
     r[1].x_max, rc[1], r[1].c.value, r[1].c.error);
}

/* (e), and the order at D = 1, Lambda = 1e-3 (the issue's) */
static void layer_order(double D, double nu, double Lambda)
{
  ehl_options o;
  ehl_result rows[5];
  const char *names[3] = {"c", "A", "B"};
  int rc;
  graded_layer(&o, D, nu);
  memset(rows, 0, sizeof rows);
  rc = ehl_convergence_study(&o, Lambda, 0.0, 200, 5, rows);
  for (int q = 0; q < 3; q++) {
    double v[3], order;
    for (int j = 0; j < 3; j++) {
      const ehl_result *r = &rows[2 + j]; /* n = 800, 1600, 3200 */
      v[j] = q == 0 ? r->c.value : q == 1 ? r->A.value : r->B.value;
    }
    order = log2((v[1] - v[0]) / (v[2] - v[1]));
    ok(rc == EHL_SUCCESS && isfinite(order) && order >= 1.8 && order <= 2.3,
       "layer (nu = %g, D = %g, Lambda = %g): %s on n = 800, 1600, 3200: "
       "%.12g, %.12g, %.12g, observed order %.3f in [1.8, 2.3]", nu, D,
       Lambda, names[q], v[0], v[1], v[2], order);
  }
}

/* the inlet-edge minimum of h (x < 0 within 0.01 of -b) of a solver */
static double inlet_min(const ehl_solver *s, double b, double *at)
{
  size_t m = ehl_solver_size(s);
  double x[1024], h[1024], best = INFINITY;
  *at = NAN;
  if (m > 1024 || ehl_solver_profile(s, x, NULL, h, NULL) != EHL_SUCCESS)
    return NAN;
  for (size_t i = 1; i + 1 < m; i++)
    if (fabs(x[i] + b) < 0.01 && h[i] < h[i - 1] && h[i] < h[i + 1] &&
        h[i] < best) {
      best = h[i];
      *at = x[i];
    }
  return best;
}

/* (f) */
static void folded_branch(void)
{
  ehl_options o;
  ehl_result r, ref, up, dry, mid, high;
  ehl_solver *s[2] = {NULL, NULL};
  int rc, rc_ref, rc_up = -1, rc_dry = -1, rc_mid, rc_high;
  double b, h_up = NAN, h_dry = NAN, x_up = NAN, x_dry = NAN;
  const char *names[4] = {"c", "A", "B", "h_min"};
  graded_layer(&o, 1e-2, 0.5);
  memset(&r, 0, sizeof r);
  memset(&ref, 0, sizeof ref);
  rc = ehl_compute(&o, 1e-6, 0.0, &r);
  o.tuning.n = 8192;
  rc_ref = ehl_compute(&o, 1e-6, 0.0, &ref);
  ok(rc == EHL_SUCCESS, "layer D = 1e-2, nu = 1/2, Lambda = 1e-6 (below the "
     "turn of the branch from 0.1): status %d on %zu intervals, %.2f s", rc,
     r.n, r.wall_s);
  for (int q = 0; q < 4; q++) {
    const ehl_estimate *e = q == 0 ? &r.c : q == 1 ? &r.A : q == 2 ? &r.B
                                                                   : &r.h_min;
    const ehl_estimate *f = q == 0   ? &ref.c
                            : q == 1 ? &ref.A
                            : q == 2 ? &ref.B
                                     : &ref.h_min;
    ok(rc == EHL_SUCCESS && rc_ref == EHL_SUCCESS &&
           fabs(e->value - f->value) <= e->error && f->error < e->error,
       "  its %s = %.12g +- %.1e covers n = 8192's %.12g +- %.1e (%.2f of "
       "the bar)", names[q], e->value, e->error, f->value, f->error,
       fabs(e->value - f->value) / e->error);
  }
  /* the two branches at 1.5e-6 on n = 400: from 0.1 down, and from a
   * near-dry start at 1e-7 up */
  o.tuning.n = 400;
  b = r.contact_halfwidth;
  if (ehl_solver_create(&o, 1e-6, &s[0]) == EHL_SUCCESS &&
      ehl_solver_create(&o, 1e-6, &s[1]) == EHL_SUCCESS) {
    rc_up = ehl_solve_continuation(s[0], 1.5e-6, 0.0, &up);
    rc_dry = ehl_solve(s[1], 1e-7, 0.0, &dry);
    if (rc_dry == EHL_SUCCESS)
      rc_dry = ehl_solve_continuation(s[1], 1.5e-6, 0.0, &dry);
    h_up = inlet_min(s[0], b, &x_up);
    h_dry = inlet_min(s[1], b, &x_dry);
  }
  ok(rc_up == EHL_SUCCESS && rc_dry == EHL_SUCCESS &&
         fabs(h_up - h_dry) > 0.05 * h_up && fabs(x_up - x_dry) > 1e-3,
     "two branches at Lambda = 1.5e-6 (n = 400): from 0.1 down c = %.10g, "
     "the inlet's minimum %.4e at x = %.5f; from the near-dry 1e-7 up c = "
     "%.10g, %.4e at x = %.5f", up.c.value, h_up, x_up, dry.c.value, h_dry,
     x_dry);
  ehl_solver_free(s[0]);
  ehl_solver_free(s[1]);
  /* the default run between the turns: the branch from 0.1, and the
   * other one reported, on its n = 400 level (the map of Lambda = 1.5e-6,
   * not quite the 1e-6 one above): nearer the near-dry branch here than a
   * hundredth of the two branches' distance, while the run's own c (n =
   * 1600 and its bars) is nearer the branch from 0.1 (n = 400 here: 9e-7
   * off, a third of that distance) */
  o.tuning.n = 0;
  memset(&mid, 0, sizeof mid);
  memset(&high, 0, sizeof high);
  rc_mid = ehl_compute(&o, 1.5e-6, 0.0, &mid);
  rc_high = ehl_compute(&o, 1e-4, 0.0, &high);
  ok(rc_mid == EHL_SUCCESS && mid.other_branch && mid.other_n == 400 &&
         rc_dry == EHL_SUCCESS && rc_up == EHL_SUCCESS &&
         fabs(mid.other_c - dry.c.value) <
             0.01 * fabs(dry.c.value - up.c.value) &&
         fabs(mid.c.value - up.c.value) <
             0.5 * fabs(dry.c.value - up.c.value) &&
         !r.other_branch && rc_high == EHL_SUCCESS && !high.other_branch,
     "the default run at 1.5e-6 (status %d): c = %.10g, and the second "
     "solution reported (other_branch %d, on n = %zu): c = %.10g, the near-"
     "dry branch's %.10g (off by %.1e, the branch from 0.1 %.10g); none at "
     "1e-6 (%d) or 1e-4 (%d, status %d)", rc_mid, mid.c.value,
     mid.other_branch, mid.other_n, mid.other_c, dry.c.value,
     fabs(mid.other_c - dry.c.value), up.c.value, r.other_branch,
     high.other_branch, rc_high);
}

/* (g) */
static void rigid_thin_layer(void)
{
  ehl_options o;
  ehl_result r, rows[3];
  int rc, rc_ref;
  const char *names[4] = {"c", "A", "B", "h_min"};
  graded_layer(&o, 1e-3, 0.5);
  memset(&r, 0, sizeof r);
  memset(rows, 0, sizeof rows);
  rc = ehl_compute(&o, 1e6, 0.0, &r);
  ok(rc == EHL_SUCCESS, "layer D = 1e-3, nu = 1/2, Lambda = 1e6: status %d "
     "on %zu intervals (finest spacing %.3g), %.2f s", rc, r.n, r.dx_min,
     r.wall_s);
  rc_ref = ehl_convergence_study(&o, 1e6, 0.0, 2048, 3, rows);
  for (int q = 0; q < 4; q++) {
    double v[3], d1, d2, r_obs, lo, hi, far;
    const ehl_estimate *e = q == 0 ? &r.c : q == 1 ? &r.A : q == 2 ? &r.B
                                                                   : &r.h_min;
    for (int j = 0; j < 3; j++)
      v[j] = q == 0 ? rows[j].c.value : q == 1 ? rows[j].A.value
             : q == 2 ? rows[j].B.value : rows[j].h_min.value;
    /* differences of one sign that at least halve (r_obs >= 2): the limit
     * v8192 + d2 / (r - 1) at order 2 (r = 4) and at the ratio seen (c's
     * 2.2: its n = 2048 is not yet asymptotic, and this limit lies beyond
     * the order-2 one, away from the run's) */
    d1 = v[1] - v[0];
    d2 = v[2] - v[1];
    r_obs = d2 != 0 ? d1 / d2 : 0.0;
    lo = v[2] + d2 / 3;
    hi = v[2] + d2 / (r_obs - 1);
    far = fmax(fabs(e->value - lo), fabs(e->value - hi));
    ok(rc == EHL_SUCCESS && rc_ref == EHL_SUCCESS && r_obs >= 2 &&
           far <= e->error,
       "  its %s = %.12g +- %.1e holds the limit of n = 2048, 4096, 8192 "
       "(%.12g, %.12g, %.12g): R(8192) = %.12g at %.2f of the bar, at the "
       "ratio %.2f seen %.12g at %.2f", names[q], e->value, e->error, v[0],
       v[1], v[2], lo, fabs(e->value - lo) / e->error, r_obs, hi,
       fabs(e->value - hi) / e->error);
  }
}

int main(void)
{
  gsl_set_error_handler_off();
  refusals();
  grids_agree();
  layer_order(1e-3, 0.5, 1.0);
  layer_order(1e-3, 0.49, 1.0);
  layer_order(1.0, 0.3, 1e-3);
  cavitating_deep_layer();
  cavitating_layer_domain();
  thick_limit();
  thin_limit();
  folded_branch();
  rigid_thin_layer();
  return tap_done();
}
