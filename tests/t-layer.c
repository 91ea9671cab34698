/* t-layer.c -- the elastic layer's kernel (lib/layer.c), alone (issue 18).
 *
 *  (a) T's limits: (1-2nu) t / (2 (1-nu)^2) as t -> 0, 2 t^3 / 3 at nu =
 *      1/2, t / 2 on the frictionless base, 1 as t -> inf;
 *  (b) the tabulated S against its quadrature, and K_D against the
 *      unsplit Fourier integral -(2/pi) Int T(kD) cos(kx) / k dk (GSL's
 *      QAWF on T itself: independent of the split into logs and S);
 *  (c) the hat coefficients on a uniform grid sum to Int K_D = -s, s =
 *      (1-2nu) D / (1-nu)^2 (bonded) or D (slip): the compliance at k = 0;
 *  (d) the deflection of a known pressure in the three limits, each error
 *      shrinking into its limit: the half-space (Hertz pressure, D = 10 to
 *      1000, up to a constant), the Winkler law -s p (a Gaussian, nu =
 *      0.3, D = 1e-2 and 1e-3), and the incompressible thin layer (nu =
 *      1/2, D = 0.04 and 0.02): delta^(k) = -(2/|k|) (2/3) |k|^3 D^3 p^(k),
 *      delta = (4/3) D^3 p'';
 *  (e) the hat matrix on any nodes against adaptive quadrature on graded
 *      ones; on uniform ones its assembly against the Toeplitz row, and the
 *      deflection at a node against the matrix row. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "ehl.h"
#include "ehl_kernel.h"
#include "layer.h"
#include "tap.h"

static void transfer_limits(void)
{
  const double nus[] = {0.0, 0.3, 0.45};
  for (int i = 0; i < 3; i++) {
    double nu = nus[i], a = (1 - 2 * nu) / (2 * (1 - nu) * (1 - nu));
    double t = 1e-6, T = ehl_layer_transfer(t, nu, EHL_BASE_BONDED);
    ok(fabs(T / t - a) <= 1e-5 * a,
       "T(t)/t at t = 1e-6, nu = %.2f: %.12g against (1-2nu)/(2(1-nu)^2) = "
       "%.12g", nu, T / t, a);
  }
  {
    double t = 1e-3, T = ehl_layer_transfer(t, 0.5, EHL_BASE_BONDED);
    ok(fabs(T / (t * t * t) - 2.0 / 3) <= 1e-5,
       "nu = 1/2: T(t)/t^3 at t = 1e-3 is %.10g against 2/3", T / (t * t * t));
    T = ehl_layer_transfer(1e-6, 0.3, EHL_BASE_SLIP);
    ok(fabs(T / 1e-6 - 0.5) <= 1e-5,
       "slip base: T_s(t)/t at t = 1e-6 is %.10g against 1/2", T / 1e-6);
  }
  {
    double worst = 0.0;
    for (int b = 0; b < 2; b++)
      for (double nu = 0.0; nu <= 0.5; nu += 0.125)
        worst = fmax(worst, fabs(ehl_layer_transfer(25.0, nu, b) - 1));
    ok(worst <= 1e-15, "T(25) = 1 to %.1e (both bases, nu = 0 to 1/2)",
       worst);
  }
}

typedef struct {
  double D, nu;
  ehl_layer_base base;
} direct_params;

static double direct_integrand(double k, void *data)
{
  const direct_params *p = data;
  return ehl_layer_transfer(k * p->D, p->nu, p->base) / k;
}

static void kernel_values(void)
{
  const double nus[] = {0.0, 0.3, 0.5};
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
  gsl_integration_workspace *wc = gsl_integration_workspace_alloc(1000);
  for (int b = 0; b < 2; b++)
    for (int i = 0; i < 3; i++) {
      ehl_layer_kernel *k = NULL;
      double worst_s = 0.0, worst_k = 0.0, D = 0.7;
      direct_params dp = {D, nus[i], b};
      gsl_function F = {direct_integrand, &dp};
      int rc = ehl_layer_kernel_create(D, nus[i], b, &k), bad = rc != 0;
      if (rc != EHL_SUCCESS)
        continue;
      for (double xi = 0.0; xi < 70; xi += 0.373)
        worst_s = fmax(worst_s, fabs(ehl_layer_S(k, xi) -
                                     ehl_layer_S_direct(xi, nus[i], b)));
      for (double x = 0.05; x < 40; x *= 1.6) {
        gsl_integration_qawo_table *t =
            gsl_integration_qawo_table_alloc(x, 1.0, GSL_INTEG_COSINE, 50);
        double r = NAN, e;
        bad |= !t || gsl_integration_qawf(&F, 0.0, 1e-13, 1000, w, wc, t, &r,
                                          &e) != GSL_SUCCESS;
        worst_k = fmax(worst_k, fabs(-M_2_PI * r - ehl_layer_kernel_at(k, x)));
        gsl_integration_qawo_table_free(t);
      }
      ok(!bad && worst_s <= 1e-13 && worst_k <= 1e-12,
         "%s base, nu = %.1f, D = %.1f: tabulated S within %.1e of its "
         "quadrature (xi = 0 to 70), K_D within %.1e of the unsplit Fourier "
         "integral (x = 0.05 to 40)", b ? "slip" : "bonded", nus[i], D,
         worst_s, worst_k);
      ehl_layer_kernel_free(k);
    }
  gsl_integration_workspace_free(w);
  gsl_integration_workspace_free(wc);
}

/* the layer's deflection of nodal p on the uniform grid x_i = x0 + i dx */
static int layer_deflection(double D, double nu, ehl_layer_base base,
                            size_t n, double dx, const double *p,
                            double *delta, double *ksum)
{
  ehl_layer_kernel *k = NULL;
  double *K = malloc(n * sizeof *K);
  int rc = K ? ehl_layer_kernel_create(D, nu, base, &k) : EHL_ENOMEM;
  if (rc == EHL_SUCCESS)
    rc = ehl_layer_influence(k, n, dx, K);
  if (rc == EHL_SUCCESS) {
    ehl_conv_direct(n, K, p, delta);
    *ksum = K[0];
    for (size_t m = 1; m < n; m++)
      *ksum += 2 * K[m];
  }
  ehl_layer_kernel_free(k);
  free(K);
  return rc;
}

static void compliance(void)
{
  const size_t n = 4001;
  double *p = calloc(n, sizeof *p), *d = malloc(n * sizeof *d);
  for (int b = 0; b < 2; b++)
    for (double D = 0.01; D <= 1.01; D *= 10) {
      double nu = 0.3, ksum = NAN, dx = 0.01;
      double s = b ? D : (1 - 2 * nu) * D / ((1 - nu) * (1 - nu));
      int rc = layer_deflection(D, nu, b, n, dx, p, d, &ksum);
      /* 2n - 1 coefficients of a few eps of dx |ln dx| each: 2e-13 of s */
      ok(rc == EHL_SUCCESS && fabs(ksum + s) <= 2e-13 * s,
         "%s base, nu = 0.3, D = %g: the hat coefficients sum to %.15g, "
         "Int K_D = -s = %.15g (%.1e relative)", b ? "slip" : "bonded", D,
         ksum, -s, fabs(ksum + s) / s);
    }
  free(p);
  free(d);
}

static void limits(void)
{
  /* the half-space: Hertz p = sqrt(1 - x^2), delta = x^2 - (1/2 + ln 2)
   * in |x| < 1 up to the layer's constant; against the discrete half-space
   * on the same grid, whose own error does not depend on D */
  {
    const size_t n = 2001;
    const double dx = 3.0 / (n - 1);
    double *p = malloc(n * sizeof *p), *d = malloc(n * sizeof *d);
    double *dh = malloc(n * sizeof *dh), *K = malloc(n * sizeof *K);
    double spread[3], ksum;
    const double Ds[3] = {10, 100, 1000};
    int all = 1;
    for (size_t i = 0; i < n; i++) {
      double x = -1.5 + (double)i * dx;
      p[i] = fabs(x) < 1 ? sqrt(1 - x * x) : 0.0;
    }
    ehl_influence(n, dx, K);
    ehl_conv_direct(n, K, p, dh);
    for (int j = 0; j < 3; j++) {
      double lo = INFINITY, hi = -INFINITY;
      all &= layer_deflection(Ds[j], 0.3, EHL_BASE_BONDED, n, dx, p, d,
                              &ksum) == EHL_SUCCESS;
      for (size_t i = 0; i < n; i++) {
        double x = -1.5 + (double)i * dx;
        if (fabs(x) <= 1) {
          lo = fmin(lo, d[i] - dh[i]);
          hi = fmax(hi, d[i] - dh[i]);
        }
      }
      spread[j] = hi - lo;
    }
    ok(all && spread[2] <= 1e-5 && spread[0] / spread[1] >= 50 &&
           spread[1] / spread[2] >= 50,
       "Hertz pressure, nu = 0.3: the layer's deflection minus the "
       "half-space's varies over |x| <= 1 by %.2e, %.2e, %.2e at D = 10, "
       "100, 1000 (a constant in the limit, the rest ~ 1/D^2)", spread[0],
       spread[1], spread[2]);
    free(p);
    free(d);
    free(dh);
    free(K);
  }
  /* the local limits, with a smooth pressure on [-3, 3] (dx = 5e-4 below
   * the smallest D: with D < dx the layer sees the interpolant's kinks,
   * and the Winkler error falls like D dx instead of D^2) */
  {
    const size_t n = 12001;
    const double dx = 6.0 / (n - 1);
    double *p = malloc(n * sizeof *p), *d = malloc(n * sizeof *d), ksum;
    double err_w[2], err_i[2];
    const double Dw[2] = {1e-2, 1e-3}, Di[2] = {0.04, 0.02};
    int all = 1;
    for (size_t i = 0; i < n; i++) {
      double x = -3 + (double)i * dx;
      p[i] = exp(-4 * x * x);
    }
    for (int j = 0; j < 2; j++) {
      double s = 0.4 * Dw[j] / 0.49, worst = 0.0; /* (1-2nu)/(1-nu)^2 D */
      all &= layer_deflection(Dw[j], 0.3, EHL_BASE_BONDED, n, dx, p, d,
                              &ksum) == EHL_SUCCESS;
      for (size_t i = 0; i < n; i++)
        worst = fmax(worst, fabs(d[i] + s * p[i]));
      err_w[j] = worst / s;
    }
    for (int j = 0; j < 2; j++) {
      double D3 = Di[j] * Di[j] * Di[j], worst = 0.0, scale = 0.0;
      all &= layer_deflection(Di[j], 0.5, EHL_BASE_BONDED, n, dx, p, d,
                              &ksum) == EHL_SUCCESS;
      for (size_t i = 0; i < n; i++) {
        double x = -3 + (double)i * dx;
        double ddp = (64 * x * x - 8) * exp(-4 * x * x); /* p'' exactly */
        worst = fmax(worst, fabs(d[i] - 4.0 / 3 * D3 * ddp));
        scale = fmax(scale, 4.0 / 3 * D3 * fabs(ddp));
      }
      err_i[j] = worst / scale;
    }
    ok(all && err_w[1] <= 1e-5 && err_w[0] / err_w[1] >= 30,
       "Gaussian pressure, nu = 0.3: max|delta + s p| / s = %.2e at D = "
       "1e-2, %.2e at 1e-3 (the Winkler law -s p, s = (1-2nu) D/(1-nu)^2)",
       err_w[0], err_w[1]);
    ok(all && err_i[1] <= 0.05 && err_i[0] / err_i[1] >= 3,
       "Gaussian pressure, nu = 1/2: max|delta - (4/3) D^3 p''| relative "
       "%.2e at D = 0.04, %.2e at 0.02 (the incompressible thin layer)",
       err_i[0], err_i[1]);
    free(p);
    free(d);
  }
}

typedef struct {
  const ehl_layer_kernel *k;
  double xm, a, b, c; /* hat on [a, c], peak at b */
} hat_params;

static double hat_integrand(double s, void *data)
{
  const hat_params *h = data;
  double w = s <= h->b ? (s - h->a) / (h->b - h->a) : (h->c - s) / (h->c - h->b);
  return s == h->xm ? 0.0 : ehl_layer_kernel_at(h->k, h->xm - s) * w;
}

/* Int K_D(xm - s) hat(s) ds by GSL's QAGS on the pieces between a, b, c
 * and xm (the log singularity at an end point of a piece) */
static double hat_quadrature(const ehl_layer_kernel *k, double xm, double a,
                             double b, double c, gsl_integration_workspace *w)
{
  hat_params h = {k, xm, a, b, c};
  gsl_function F = {hat_integrand, &h};
  double cut[4] = {a, b, c, xm}, sum = 0.0;
  /* sort the four cuts (xm may fall anywhere) */
  for (int i = 0; i < 4; i++)
    for (int j = i + 1; j < 4; j++)
      if (cut[j] < cut[i]) {
        double t = cut[i];
        cut[i] = cut[j];
        cut[j] = t;
      }
  for (int i = 0; i < 3; i++) {
    double lo = fmax(cut[i], a), hi = fmin(cut[i + 1], c), r, e;
    if (hi > lo && gsl_integration_qags(&F, lo, hi, 1e-16, 1e-13, 1000, w, &r,
                                        &e) == GSL_SUCCESS)
      sum += r;
    else if (hi > lo)
      return NAN;
  }
  return sum;
}

/* (e) the matrix of hats on any nodes: on uniform nodes it is the
 * Toeplitz of ehl_layer_influence; on graded nodes each entry is the
 * adaptive quadrature of K_D against the hat; the deflection at a node is
 * the matrix row's product */
static void hat_matrix(void)
{
  const size_t n = 121;
  const double Ds[3] = {0.02, 0.5, 50};
  double *x = malloc(n * sizeof *x), *K = malloc(n * n * sizeof *K);
  double *T = malloc(n * sizeof *T), *p = malloc(n * sizeof *p);
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
  for (int d = 0; d < 3; d++) {
    ehl_layer_kernel *k = NULL;
    double dx = 0.05, worst_t = 0.0, worst_q = 0.0, worst_at = 0.0, big = 0.0;
    int rc = ehl_layer_kernel_create(Ds[d], 0.3, EHL_BASE_BONDED, &k);
    for (size_t i = 0; i < n; i++)
      x[i] = -3 + (double)i * dx;
    if (rc == EHL_SUCCESS)
      rc = ehl_layer_influence(k, n, dx, T);
    if (rc == EHL_SUCCESS)
      rc = ehl_layer_hat_matrix(k, n, x, K);
    /* (the end columns are half hats: the Toeplitz's are whole) */
    for (size_t m = 0; rc == EHL_SUCCESS && m < n; m++)
      for (size_t j = 1; j + 1 < n; j++) {
        size_t dd = m > j ? m - j : j - m;
        big = fmax(big, fabs(T[dd]));
        worst_t = fmax(worst_t, fabs(K[m * n + j] - T[dd]));
      }
    /* graded: x = 3 sinh(2 t) / sinh(2), t uniform in [-1, 1] */
    for (size_t i = 0; i < n; i++) {
      x[i] = 3 * sinh(2 * (-1 + 2.0 * (double)i / (double)(n - 1))) / sinh(2);
      p[i] = exp(-x[i] * x[i]);
    }
    if (rc == EHL_SUCCESS)
      rc = ehl_layer_hat_matrix(k, n, x, K);
    for (size_t m = 5; rc == EHL_SUCCESS && m < n; m += 23)
      for (size_t j = 1; j + 1 < n; j += 7) {
        double q = hat_quadrature(k, x[m], x[j - 1], x[j], x[j + 1], w);
        worst_q = fmax(worst_q, isfinite(q) ? fabs(K[m * n + j] - q) : INFINITY);
      }
    for (size_t m = 0; rc == EHL_SUCCESS && m < n; m += 10) {
      double row = 0.0;
      for (size_t j = 0; j < n; j++)
        row += K[m * n + j] * p[j];
      worst_at = fmax(worst_at, fabs(ehl_layer_deflection_at(k, n, x, p, x[m]) -
                                     row));
    }
    /* the two sum the three parts of each coefficient (each ~ dx |ln dx|
     * = 0.15, cancelling to as little as 1e-3 of it) in another order:
     * within a few eps of the parts, 2e-14 */
    ok(rc == EHL_SUCCESS && worst_t <= 2e-14 && worst_q <= 1e-12 &&
           worst_at <= 1e-14,
       "D = %g: hat matrix on uniform nodes = the Toeplitz coefficients (inner columns) to "
       "%.1e (entries up to %.2g); on graded nodes within %.1e of adaptive quadrature; "
       "the deflection at nodes = the row product to %.1e", Ds[d], worst_t,
       big, worst_q, worst_at);
    ehl_layer_kernel_free(k);
  }
  gsl_integration_workspace_free(w);
  free(x);
  free(K);
  free(T);
  free(p);
}

int main(void)
{
  gsl_set_error_handler_off(); /* the quadratures report by status */
  transfer_limits();
  kernel_values();
  compliance();
  limits();
  hat_matrix();
  return tap_done();
}
