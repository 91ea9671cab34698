/* t-study.c -- the near-dry regime and the study functions: the grid-
 * refinement order at Lambda = 1e-3, the state at 1e-4 (positive film, load,
 * first integral, c between c(1e-3) and c_dry), the power-law fit against a
 * closed form, and the boundary-layer exponents on a short Lambda range. */
#include <math.h>
#include <stdlib.h>

#include "solver_impl.h"
#include "tap.h"

static void refinement_order(void)
{
  ehl_result rows[4];
  ehl_options o;
  ehl_options_default(&o);
  int rc = ehl_convergence_study(&o, 1e-3, 0.0, 4096, 4, rows);
  ok(rc == EHL_SUCCESS, "convergence study at Lambda=1e-3 on n=4096..32768");
  for (int q = 0; q < 3; q++) {
    double v[4];
    for (int k = 0; k < 4; k++)
      v[k] = q == 0 ? rows[k].c.value : q == 1 ? rows[k].A.value : rows[k].B.value;
    double p = log2((v[2] - v[1]) / (v[3] - v[2]));
    ok(p > 1.8 && p < 2.3, "Lambda=1e-3: observed order of %s %.3f in [1.8, 2.3] "
       "(second-order upwind, grids 8192..32768)", q == 0 ? "c" : q == 1 ? "A" : "B", p);
  }
}

static void near_dry_state(void)
{
  ehl_options o;
  ehl_solver *s;
  ehl_result r, r3;
  ehl_options_default(&o);
  o.tuning.n = 65536;
  ehl_solver_create(&o, 1e-4, &s);
  int rc = ehl_solve_continuation(s, 1e-3, 0.0, &r3);
  ok(rc == EHL_SUCCESS, "Lambda=1e-3 on n=65536 from a cold start");
  rc = ehl_solve_continuation(s, 1e-4, 0.0, &r);
  ok(rc == EHL_SUCCESS, "Lambda=1e-4 on n=65536 by continuation (%d Newton)",
     r.newton_iterations);
  double *u = ehl_solver_state(s), hmin = INFINITY;
  ehl_film(s, u, u[s->n], s->delta, s->h);
  for (size_t i = 0; i < s->n; i++)
    hmin = fmin(hmin, s->h[i]);
  ok(hmin > 0, "Lambda=1e-4: h > 0 at every node (min %.3e)", hmin);
  ok(r.load_error < 1e-12, "Lambda=1e-4: load balance %.1e < 1e-12", r.load_error);
  ok(r.flux_error < 1e-6, "Lambda=1e-4: first integral constant to %.1e < 1e-6",
     r.flux_error);
  ok(r3.c.value < r.c.value && r.c.value < 0.5 + M_LN2,
     "c(1e-3) = %.8f < c(1e-4) = %.8f < c_dry = %.8f", r3.c.value, r.c.value,
     0.5 + M_LN2);
  ehl_solver_free(s);
}

static void fit_closed_form(void)
{
  /* y = 2.385 x^0.4 exactly: the fit returns it with a vanishing interval;
   * with a known multiplicative wiggle the interval must cover the truth */
  double x[6], y[6], yw[6];
  ehl_fit f;
  for (int i = 0; i < 6; i++) {
    x[i] = pow(10.0, -6 + i);
    y[i] = 2.385 * pow(x[i], 0.4);
    yw[i] = y[i] * (1 + 0.01 * (i % 2 ? 1 : -1));
  }
  ehl_fit_power(6, x, y, &f);
  ok(fabs(f.exponent - 0.4) < 1e-12 && fabs(f.prefactor / 2.385 - 1) < 1e-12,
     "power fit of an exact power law: exponent %.15f prefactor %.15f", f.exponent,
     f.prefactor);
  ehl_fit_power(6, x, yw, &f);
  ok(fabs(f.exponent - 0.4) <= f.exponent_ci && fabs(f.prefactor - 2.385) <= f.prefactor_ci,
     "power fit with +-1%% wiggle: exponent %.5f +- %.5f and prefactor %.4f +- "
     "%.4f cover 0.4 and 2.385", f.exponent, f.exponent_ci, f.prefactor, f.prefactor_ci);
  ok(ehl_fit_power(2, x, y, &f) == EHL_EINVAL, "two points: EINVAL");
  y[3] = -1;
  ok(ehl_fit_power(6, x, y, &f) == EHL_EINVAL, "a negative value: EINVAL");
}

/* y = C x^k (1 + a s + b s^2 + c s^3), s = x^(1/5), over 1e-12..1e-2 (the
 * boundary-layer study's range and its correction variable): the pure
 * power law's interval misses k, the corrected fit's covers k and C and
 * is narrower than the pure fit's error */
static void fit_corrected(void)
{
  double x[11], y[11], yc[11];
  const double C = 0.3881, k = 0.6;
  ehl_fit f, g;
  int rc;
  for (int i = 0; i < 11; i++) {
    double s;
    x[i] = pow(10.0, -12 + i);
    s = pow(x[i], 0.2);
    y[i] = C * pow(x[i], k) * (1 + 0.05 * s + 0.08 * s * s + 0.1 * s * s * s);
    yc[i] = C * pow(x[i], k) * exp(0.05 * s - 0.02 * s * s);
  }
  ehl_fit_power(11, x, y, &g);
  ok(fabs(g.exponent - k) > g.exponent_ci,
     "pure power law of a corrected one: exponent %.5f +- %.1e misses %g "
     "(the bias the corrections remove)", g.exponent, g.exponent_ci, k);
  rc = ehl_fit_power_corrected(11, x, y, 0.2, 2, &f);
  ok(rc == EHL_SUCCESS && f.corrections == 2 && fabs(f.exponent - k) <= f.exponent_ci &&
         fabs(f.prefactor - C) <= f.prefactor_ci &&
         f.exponent_ci < fabs(g.exponent - k),
     "corrected fit (2 terms, a third in the data): exponent %.6f +- %.1e, "
     "prefactor %.6f +- %.1e cover %g and %g", f.exponent, f.exponent_ci,
     f.prefactor, f.prefactor_ci, k, C);
  ehl_fit_power_corrected(11, x, yc, 0.2, 2, &f);
  ok(fabs(f.exponent - k) < 1e-12 && fabs(f.prefactor / C - 1) < 1e-12,
     "corrected fit of an exact ln y = ln C + k ln x + b1 s + b2 s^2: "
     "exponent %.15f, prefactor %.15f", f.exponent, f.prefactor);
  ehl_fit_power_corrected(4, x, y, 0.2, 2, &f);
  ok(f.corrections == 0, "4 points leave no room for a correction: %d",
     f.corrections);
  ok(ehl_fit_power_corrected(11, x, y, 0, 2, &f) == EHL_EINVAL,
     "correction exponent 0: EINVAL");
}

/* Film thicknesses follow Lambda^(3/5) already at 1e-4..1e-3; the widths and
 * A carry O(Lambda^(1/5)) relative corrections there, so their local slopes
 * must move toward the theory as Lambda falls. */
static void layer_exponents(void)
{
  double L[3] = {1e-4, 1e-3, 1e-2}, h0[3], hmin[3], A[3], off[3], inl[3];
  ehl_options o;
  ehl_options_default(&o);
  o.driver.tol = 1e-5;
  for (int k = 0; k < 3; k++) {
    ehl_result r;
    o.tuning.n = k == 0 ? 65536 : 32768;
    int rc = ehl_compute(&o, L[k], 0.0, &r);
    ok(rc == EHL_SUCCESS, "Lambda=%g solved with error bars (n=%zu)", L[k], r.n);
    h0[k] = r.h0.value;
    hmin[k] = r.h_min.value;
    A[k] = r.A.value;
    off[k] = r.outlet_offset.value;
    inl[k] = r.inlet_width.value;
  }
  double s_h0 = log10(h0[1] / h0[0]), s_hmin = log10(hmin[1] / hmin[0]);
  ok(fabs(s_h0 - 0.6) < 0.01, "h(0) ~ Lambda^%.4f over 1e-4..1e-3 (theory 3/5; "
     "window 0.01 for the O(Lambda^(1/5)) correction)", s_h0);
  ok(fabs(s_hmin - 0.6) < 0.01, "h_min ~ Lambda^%.4f over 1e-4..1e-3 (theory 3/5)",
     s_hmin);
  double a_lo = log10(A[1] / A[0]), a_hi = log10(A[2] / A[1]);
  ok(a_hi < a_lo && a_lo < 0.8, "A's local exponent rises toward 4/5 as Lambda "
     "falls: %.4f (1e-3..1e-2) < %.4f (1e-4..1e-3) < 0.8", a_hi, a_lo);
  double w_lo = log10(inl[1] / inl[0]), w_hi = log10(inl[2] / inl[1]);
  ok(fabs(w_lo - 0.4) < fabs(w_hi - 0.4) && fabs(w_lo - 0.4) < 0.02,
     "inlet width ~ Lambda^%.4f over 1e-4..1e-3, closer to 2/5 than %.4f at "
     "1e-3..1e-2", w_lo, w_hi);
  double o_lo = log10(off[1] / off[0]), o_hi = log10(off[2] / off[1]);
  ok(o_hi < o_lo && o_lo < 0.4, "outlet offset's local exponent rises toward 2/5: "
     "%.4f < %.4f < 0.4", o_hi, o_lo);
}

int main(void)
{
  fit_closed_form();
  fit_corrected();
  refinement_order();
  near_dry_state();
  layer_exponents();
  return tap_done();
}
