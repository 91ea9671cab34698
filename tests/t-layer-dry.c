/* t-layer-dry.c -- the dry contact of the elastic layer (lib/layer_dry.c).
 *
 *  (a) the series: b with the modes doubled (the accuracy the header
 *      states), the load by Gauss-Legendre in theta (exact for the series),
 *      the gap inside from the series' own deflection;
 *  (b) an independent path: the gap from layer.c's hats
 *      (ehl_layer_deflection_at on a fine table of the pressure) vanishes
 *      inside to the table's interpolation error and is positive outside;
 *      p >= 0 on the table;
 *  (c) the limits, each error shrinking into its limit: Hertz for D = 10,
 *      100, 1000 (b -> 1, p -> sqrt(1 - x^2), c - c_dry -> ln D + S(0),
 *      the constant part of the layer's kernel over the contact); Winkler
 *      for nu = 0.3, D = 1e-2, 1e-3 (b -> (3 pi s/8)^(1/3), p -> (b^2 -
 *      x^2)/s); the incompressible thin layer for nu = 1/2, D = 1e-2, 3e-3,
 *      1e-3 (delta = (4/3) D^3 p'': p = (b^2 - x^2)^2/(16 D^3), c = b^2/3,
 *      b^5 = 15 pi D^3 / 2); the frictionless base's Winkler law (s = D);
 *  (d) every EHL_EINVAL, and a solve afterwards. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "ehl.h"
#include "layer.h"
#include "layer_dry.h"
#include "tap.h"

static const double PI = 3.14159265358979323846;
static const double LOAD = 1.5707963267948966; /* pi/2 */
static gsl_integration_glfixed_table *gl;

/* Int p dx = b Int_0^pi p(b cos theta) sin theta dtheta: 512 points on 8
 * panels integrate the series (a trigonometric polynomial of degree <=
 * 2 MAX_MODES) to round-off */
static double load_of(const ehl_layer_dry *d)
{
  double sum = 0.0;
  for (int j = 0; j < 8; j++)
    for (size_t q = 0; q < gl->n; q++) {
      double th, w;
      gsl_integration_glfixed_point(j * PI / 8, (j + 1) * PI / 8, q, &th, &w,
                                    gl);
      sum += w * d->b * sin(th) * ehl_layer_dry_pressure(d, d->b * cos(th));
    }
  return sum;
}

typedef struct {
  double gap_in, gap_out_min, p_min; /* from layer.c's hats */
} hats_check;

/* the pressure on MT clustered nodes, and layer.c's deflection of its
 * hats at points inside (the gap's error: interpolation) and outside */
enum { MT = 401 };
static hats_check check_with_hats(const ehl_layer_kernel *k,
                                  const ehl_layer_dry *d)
{
  hats_check r = {0.0, INFINITY, INFINITY};
  double *x = malloc(MT * sizeof *x), *p = malloc(MT * sizeof *p);
  const double out[] = {1.02, 1.05, 1.1, 1.3, 1.6, 2.0, 3.0};
  for (int i = 0; i < MT; i++) {
    x[i] = -d->b * cos(PI * i / (MT - 1));
    p[i] = ehl_layer_dry_pressure(d, x[i]);
  }
  x[0] = -d->b;
  x[MT - 1] = d->b;
  for (size_t i = 0; i < d->m; i++)
    r.p_min = fmin(r.p_min, d->p[i]);
  for (int j = 1; j <= 7; j++) {
    double xq = d->b * (j / 8.0);
    double h = xq * xq - d->c - ehl_layer_deflection_at(k, MT, x, p, xq);
    r.gap_in = fmax(r.gap_in, fabs(h));
  }
  for (int j = 0; j < 7; j++) {
    double xq = d->b * out[j];
    double h = xq * xq - d->c - ehl_layer_deflection_at(k, MT, x, p, xq);
    r.gap_out_min = fmin(r.gap_out_min, h / (xq * xq - d->b * d->b));
  }
  free(x);
  free(p);
  return r;
}

/* the checks every contact passes */
static void common_checks(const ehl_layer_kernel *k, double D,
                          const ehl_layer_dry *d, const char *what)
{
  double worst = 0.0, pmax = ehl_layer_dry_pressure(d, 0.0);
  /* the deflection's log part and its smooth rest are each about (2/pi)
   * load |ln D| and cancel to b^2 for small D: round-off 100 n eps of that */
  double tol = fmax(1e-10 * d->b * d->b, 100 * (double)d->n_modes * 2.2e-16 *
                                             LOAD * (1 + fabs(log(D))));
  hats_check h = check_with_hats(k, d);
  for (int j = 0; j < 9; j++) {
    double x = d->b * cos((2 * j + 1) * PI / 40); /* between collocation pts */
    worst = fmax(worst, fabs(ehl_layer_dry_gap(k, D, d, x)));
  }
  is_rel(load_of(d), LOAD, 1e-12, "%s: load Int p (GL in theta), 1e-12", what);
  ok(worst <= tol,
     "%s: series gap between the collocation points, max |h| = %.1e <= %.1e "
     "(1e-10 b^2, or 100 n eps L (1 + |ln D|): round-off)", what, worst, tol);
  ok(h.gap_in <= 2e-4 * d->b * d->b,
     "%s: hats gap inside (layer.c, %d nodes), max |h| = %.1e <= 2e-4 b^2 "
     "(a square-root edge on hats)", what, MT, h.gap_in);
  ok(h.gap_out_min > 0,
     "%s: hats gap outside x = 1.02 b .. 3 b positive, min h/(x^2-b^2) = "
     "%.3g", what, h.gap_out_min);
  ok(h.p_min >= -1e-12 * pmax, "%s: p >= 0 on the table, min %.2e", what,
     h.p_min);
}

/* b with the modes doubled: the accuracy of ehl_layer_dry_contact */
static void doubled(const ehl_layer_kernel *k, double D, double nu,
                    const ehl_layer_dry *d, const char *what)
{
  ehl_layer_dry f = {0};
  size_t n2 = 2 * d->n_modes > 128 ? 128 : 2 * d->n_modes;
  int rc = ehl_layer_dry_contact_n(k, D, nu, LOAD, n2, &f);
  ok(rc == 0 && fabs(d->b - f.b) <= 1e-8 * f.b,
     "%s: b (%zu modes) against %zu modes: rel %.1e <= 1e-8 (the header's "
     "bound); c: %.1e", what, d->n_modes, n2, fabs(d->b - f.b) / f.b,
     fabs(d->c - f.c) / fabs(f.c));
  ehl_layer_dry_free(&f);
}

static void hertz(void)
{
  const double Ds[] = {10, 100, 1000};
  double prev_b = INFINITY, prev_p = INFINITY, prev_c = INFINITY;
  double c_dry = 0.5 + log(2.0);
  for (int i = 0; i < 3; i++) {
    ehl_layer_kernel *k = NULL;
    ehl_layer_dry d = {0};
    double D = Ds[i], dp = 0.0, dc;
    char what[64];
    int rc = ehl_layer_kernel_create(D, 0.3, EHL_BASE_BONDED, &k);
    if (rc == 0)
      rc = ehl_layer_dry_contact(k, D, 0.3, LOAD, &d);
    ok(rc == 0, "Hertz limit D = %g: contact found (%d)", D, rc);
    if (rc) {
      ehl_layer_kernel_free(k);
      continue;
    }
    snprintf(what, sizeof what, "D = %g, nu = 0.3", D);
    common_checks(k, D, &d, what);
    doubled(k, D, 0.3, &d, what);
    for (int j = 0; j <= 20; j++) {
      double x = -1 + j / 10.0;
      dp = fmax(dp, fabs(ehl_layer_dry_pressure(&d, x) -
                         sqrt(fmax(0, 1 - x * x))));
    }
    dc = d.c - c_dry - (log(D) + ehl_layer_S(k, 0));
    diag("D = %g: b = %.12f, 1 - b = %.3e, max |p - sqrt(1-x^2)| = %.3e, "
         "c = %.10f, c - c_dry = %.10f, c - c_dry - ln D - S(0) = %.3e", D,
         d.b, 1 - d.b, dp, d.c, d.c - c_dry, dc);
    ok(fabs(1 - d.b) < prev_b && dp < prev_p && fabs(dc) < prev_c,
       "Hertz limit D = %g: |1 - b| = %.2e, max |p - sqrt(1 - x^2)| = %.2e, "
       "|c - c_dry - ln D - S(0)| = %.2e, each below D = %g's", D,
       fabs(1 - d.b), dp, fabs(dc), i ? Ds[i - 1] : INFINITY);
    prev_b = fabs(1 - d.b);
    prev_p = dp;
    prev_c = fabs(dc);
    ehl_layer_dry_free(&d);
    ehl_layer_kernel_free(k);
  }
}

static void winkler(ehl_layer_base base)
{
  const double Ds[] = {1e-2, 1e-3}, nu = 0.3;
  double prev_b = INFINITY, prev_p = INFINITY;
  for (int i = 0; i < 2; i++) {
    ehl_layer_kernel *k = NULL;
    ehl_layer_dry d = {0};
    double D = Ds[i], dp = 0.0, s, alpha;
    char what[64];
    int rc = ehl_layer_kernel_create(D, nu, base, &k);
    s = base == EHL_BASE_SLIP ? D : (1 - 2 * nu) * D / ((1 - nu) * (1 - nu));
    alpha = cbrt(3 * PI * s / 8);
    if (rc == 0)
      rc = ehl_layer_dry_contact(k, D, nu, LOAD, &d);
    ok(rc == 0, "Winkler limit D = %g (%s base): contact found (%d)", D,
       base == EHL_BASE_SLIP ? "slip" : "bonded", rc);
    if (rc) {
      ehl_layer_kernel_free(k);
      continue;
    }
    snprintf(what, sizeof what, "D = %g, nu = 0.3%s", D,
             base == EHL_BASE_SLIP ? ", slip" : "");
    common_checks(k, D, &d, what);
    if (base == EHL_BASE_BONDED)
      doubled(k, D, nu, &d, what);
    for (int j = 0; j <= 40; j++) {
      double x = alpha * (-1 + j / 20.0);
      dp = fmax(dp, fabs(ehl_layer_dry_pressure(&d, x) -
                         fmax(0, alpha * alpha - x * x) / s));
    }
    dp /= alpha * alpha / s;
    diag("D = %g (%s): s = %.6e, b = %.12f, alpha = (3 pi s/8)^(1/3) = "
         "%.12f, b/alpha - 1 = %.3e, max |p - (alpha^2 - x^2)/s| / p_W(0) = "
         "%.3e, c = %.10f, c/alpha^2 - 1 = %.3e", D,
         base == EHL_BASE_SLIP ? "slip" : "bonded", s, d.b, alpha,
         d.b / alpha - 1, dp, d.c, d.c / (alpha * alpha) - 1);
    ok(fabs(d.b / alpha - 1) < prev_b && dp < prev_p && dp < 0.1,
       "Winkler limit %s: |b/alpha - 1| = %.2e, max |p - p_W| / p_W(0) = "
       "%.2e, shrinking with D (below 0.1)", what, fabs(d.b / alpha - 1),
       dp);
    prev_b = fabs(d.b / alpha - 1);
    prev_p = dp;
    ehl_layer_dry_free(&d);
    ehl_layer_kernel_free(k);
  }
}

static void incompressible(void)
{
  const double Ds[] = {1e-2, 3e-3, 1e-3};
  double prev_b = INFINITY, prev_p = INFINITY, prev_c = INFINITY;
  for (int i = 0; i < 3; i++) {
    ehl_layer_kernel *k = NULL;
    ehl_layer_dry d = {0};
    double D = Ds[i], dp = 0.0, beta = pow(15 * D * D * D * LOAD, 0.2), p0;
    char what[64];
    int rc = ehl_layer_kernel_create(D, 0.5, EHL_BASE_BONDED, &k);
    if (rc == 0)
      rc = ehl_layer_dry_contact(k, D, 0.5, LOAD, &d);
    ok(rc == 0, "incompressible limit D = %g: contact found (%d)", D, rc);
    if (rc) {
      ehl_layer_kernel_free(k);
      continue;
    }
    snprintf(what, sizeof what, "D = %g, nu = 1/2", D);
    common_checks(k, D, &d, what);
    doubled(k, D, 0.5, &d, what);
    p0 = pow(beta, 4) / (16 * D * D * D);
    for (int j = 0; j <= 40; j++) {
      double x = beta * (-1 + j / 20.0), q = fmax(0, beta * beta - x * x);
      dp = fmax(dp, fabs(ehl_layer_dry_pressure(&d, x) -
                         q * q / (16 * D * D * D)));
    }
    dp /= p0;
    diag("D = %g: b = %.12f, beta = (15 pi D^3/2)^(1/5) = %.12f, b/beta - 1 "
         "= %.3e, max |p - (beta^2-x^2)^2/(16 D^3)| / p(0) = %.3e, "
         "c/(beta^2/3) - 1 = %.3e", D, d.b, beta, d.b / beta - 1, dp,
         3 * d.c / (beta * beta) - 1);
    ok(fabs(d.b / beta - 1) < prev_b && dp < prev_p &&
           fabs(3 * d.c / (beta * beta) - 1) < prev_c && dp < 0.2,
       "incompressible limit %s: |b/beta - 1| = %.2e, max |p - p_I| / p_I(0) "
       "= %.2e, |3c/beta^2 - 1| = %.2e, shrinking with D (p below 0.2)", what,
       fabs(d.b / beta - 1), dp, fabs(3 * d.c / (beta * beta) - 1));
    prev_b = fabs(d.b / beta - 1);
    prev_p = dp;
    prev_c = fabs(3 * d.c / (beta * beta) - 1);
    ehl_layer_dry_free(&d);
    ehl_layer_kernel_free(k);
  }
}

static void bad_calls(void)
{
  ehl_layer_kernel *k = NULL;
  ehl_layer_dry d = {0};
  const double D = 0.5;
  int rc = ehl_layer_kernel_create(D, 0.3, EHL_BASE_BONDED, &k), bad = 0;
  if (rc) {
    ok(0, "kernel for the bad calls (%d)", rc);
    return;
  }
  bad |= ehl_layer_dry_contact(NULL, D, 0.3, LOAD, &d) != EHL_EINVAL;
  bad |= ehl_layer_dry_contact(k, D, 0.3, LOAD, NULL) != EHL_EINVAL;
  bad |= ehl_layer_dry_contact(k, 0.0, 0.3, LOAD, &d) != EHL_EINVAL;
  bad |= ehl_layer_dry_contact(k, NAN, 0.3, LOAD, &d) != EHL_EINVAL;
  bad |= ehl_layer_dry_contact(k, INFINITY, 0.3, LOAD, &d) != EHL_EINVAL;
  bad |= ehl_layer_dry_contact(k, 2 * D, 0.3, LOAD, &d) != EHL_EINVAL;
  bad |= ehl_layer_dry_contact(k, D, -0.1, LOAD, &d) != EHL_EINVAL;
  bad |= ehl_layer_dry_contact(k, D, 0.6, LOAD, &d) != EHL_EINVAL;
  bad |= ehl_layer_dry_contact(k, D, 0.3, 0.0, &d) != EHL_EINVAL;
  bad |= ehl_layer_dry_contact(k, D, 0.3, -1.0, &d) != EHL_EINVAL;
  bad |= ehl_layer_dry_contact(k, D, 0.3, NAN, &d) != EHL_EINVAL;
  bad |= ehl_layer_dry_contact_n(k, D, 0.3, LOAD, 513, &d) != EHL_EINVAL;
  ok(!bad && d.x == NULL && d.b == 0,
     "EHL_EINVAL for NULL k or out, D <= 0, NaN, inf or not k's, nu outside "
     "[0, 1/2], load <= 0 or NaN, 513 modes; *out untouched");
  ehl_layer_dry_free(NULL);
  /* then a good call, at another load: the Winkler-Hertz mix scales */
  rc = ehl_layer_dry_contact(k, D, 0.3, 2 * LOAD, &d);
  ok(rc == 0 && fabs(load_of(&d) - 2 * LOAD) <= 1e-12 * 2 * LOAD &&
         d.b > 0 && d.b < sqrt(2.0),
     "after them, D = 0.5 under load pi: b = %.10f (< sqrt 2, Hertz's), "
     "load to %.1e", d.b, fabs(load_of(&d) - 2 * LOAD));
  ehl_layer_dry_free(&d);
  ok(d.x == NULL && d.p == NULL && d.a == NULL && d.m == 0,
     "ehl_layer_dry_free zeroes the struct");
  ehl_layer_kernel_free(k);
}

int main(void)
{
  gsl_set_error_handler_off();
  gl = gsl_integration_glfixed_table_alloc(64); /* tabulated in GSL (50:
                                                 computed, 6e-12) */
  hertz();
  winkler(EHL_BASE_BONDED);
  winkler(EHL_BASE_SLIP);
  incompressible();
  bad_calls();
  gsl_integration_glfixed_table_free(gl);
  return tap_done();
}
