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
 *      deflection at a node against the matrix row;
 *  (f) the piecewise-quadratic pressure: the bubble's deflection against
 *      adaptive quadrature of K_D and against tents of exact hats, and the
 *      incompressible thin layer's deflection of a Gaussian on nodes
 *      coarser than D: the hats' off by O(1), the quadratic's error
 *      falling like dx^2. */
#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <time.h>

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

/* ---- (f) the fast rule against references ---------------------------- */

/* Int_0^1 ln|xi - tau| {1, tau} dtau at complex (or real) xi, in long
 * double: the closed form for |xi| < 16 (cancelling ~ 1e-19 xi^2), the
 * series in 1/xi beyond (40 terms: 16^-40) */
static void hat_integrals_ld(long double complex xi, long double *g0,
                             long double *g1)
{
  if (cabsl(xi) >= 16) {
    long double complex r = 1 / xi, s0 = 0, s1 = 0, la = clogl(xi);
    for (int j = 40; j >= 1; j--) {
      s0 = (s0 + 1.0L / ((long double)j * (j + 1))) * r;
      s1 = (s1 + 1.0L / ((long double)j * (j + 1) * (j + 2))) * r;
    }
    *g0 = creall(la - s0);
    *g1 = *g0 - creall(0.5L * la - s1);
    return;
  }
  {
    long double complex b = xi - 1;
    long double complex t0 = xi != 0 ? clogl(xi) : 0, t1 = b != 0 ? clogl(b) : 0;
    *g0 = creall(xi * t0 - b * t1) - 1;
    *g1 = creall(0.5L * (xi * xi * t0 - (xi * xi - 1) * t1) - (2 * xi + 1) / 4);
  }
}

/* Int over [a, b] of ln|z - s| times (b - s)/H and (s - a)/H, z = xm + i y */
static void log_pair_ld(double xm, double y, double a, double b,
                        long double *F, long double *R)
{
  long double H = (long double)b - a, g0, g1;
  hat_integrals_ld(((long double)xm - a + I * (long double)y) / H, &g0, &g1);
  *F = H * (0.5L * logl(H) + g0 - g1);
  *R = H * (0.5L * logl(H) + g1);
}

/* Int over [a, b] of S(|xm - s| / D) times the same, 16-point Gauss-
 * Legendre on panels D/4 wide within XI_MAX D of xm (S analytic within D
 * of the axis: 16^-32), a tenth of the distance beyond, split at xm, the
 * sums in long double */
static void s_pair_ld(const ehl_layer_kernel *k, double D, double xm,
                      double a, double b, gsl_integration_glfixed_table *g,
                      long double *F, long double *R)
{
  double s = a;
  *F = *R = 0.0L;
  while (s < b) {
    double dist = s >= xm ? s - xm : xm - s, step, e;
    step = dist < EHL_LAYER_XI_MAX * D ? 0.25 * D : fmax(0.25 * D, 0.1 * dist);
    e = fmin(b, s + step);
    if (s < xm && e > xm)
      e = xm;
    for (size_t i = 0; i < 16; i++) {
      /* the point t from s, its distance from xm - s: not from xm - (s +
       * t), which would carry xm's rounding (1e-14 of D at |xm| = 1e3 D) */
      double t, w, v;
      gsl_integration_glfixed_point(0.0, e - s, i, &t, &w, g);
      v = ehl_layer_S(k, ((xm - s) - t) / D);
      *F += (long double)w * v * ((long double)b - s - t) / ((long double)b - a);
      *R += (long double)w * v * ((long double)s - a + t) / ((long double)b - a);
    }
    s = e;
  }
}

/* the hat matrix entry by entry in long double: the two logs in closed
 * form and S by panels over every interval whole, as the reference path,
 * but without its cancellation (the logs' H ln H against K_D) or its
 * 3- and 5-point rules */
static void hat_matrix_ld(const ehl_layer_kernel *k, double D, size_t n,
                          const double *x, size_t nq, const double *xq,
                          gsl_integration_glfixed_table *g, double *kmat)
{
  const long double two_pi = 0.636619772367581343075535053490057448L;
  for (size_t m = 0; m < nq; m++) {
    long double *row = calloc(n, sizeof *row);
    for (size_t e = 0; row && e + 1 < n; e++) {
      double a = x[e], b = x[e + 1];
      double xm = xq[m], dist = xm < a ? a - xm : xm > b ? xm - b : 0.0;
      long double F0, R0, F1, R1, F2, R2;
      if (dist > EHL_LAYER_XI_MAX * D)
        continue;
      log_pair_ld(xm, 0.0, a, b, &F0, &R0);
      log_pair_ld(xm, D, a, b, &F1, &R1);
      s_pair_ld(k, D, xm, a, b, g, &F2, &R2);
      row[e] += two_pi * (F0 - F1 - F2);
      row[e + 1] += two_pi * (R0 - R1 - R2);
    }
    for (size_t j = 0; j < n; j++)
      kmat[m * n + j] = row ? (double)row[j] : NAN;
    free(row);
  }
}

/* nodes on [-L, L]: uniform, cosine (Chebyshev-Lobatto) or sinh-graded,
 * symmetric bit for bit */
static void test_nodes(int kind, size_t n, double L, double *x)
{
  for (size_t i = 0; i < n; i++) {
    double u = -1 + 2.0 * (double)i / (double)(n - 1);
    x[i] = kind == 0   ? L * u
           : kind == 1 ? -L * cos(M_PI * (double)i / (double)(n - 1))
                       : L * sinh(2 * u) / sinh(2);
  }
  for (size_t i = 0; i < n / 2; i++)
    x[n - 1 - i] = -x[i];
  if (n % 2)
    x[n / 2] = 0.0;
}

/* max over rows of max_j |A - B| / scale, the scale the row's largest
 * entry or floor if larger (nu = 1/2 with h >> D: the entries, O(D^2/h),
 * are what is left of parts O(D), and carry eps D of them) */
static double row_error(size_t n, const double *A, const double *B,
                        double floor)
{
  double worst = 0.0;
  for (size_t m = 0; m < n; m++) {
    double scale = floor, e = 0.0;
    for (size_t j = 0; j < n; j++) {
      scale = fmax(scale, fabs(B[m * n + j]));
      e = fmax(e, fabs(A[m * n + j] - B[m * n + j]));
    }
    worst = fmax(worst, scale > 0 ? e / scale : e);
  }
  return worst;
}

/* the fitted series against the Chebyshev table of S they come from */
static void fits(void)
{
  for (int b = 0; b < 2; b++)
    for (int i = 0; i < 3; i++) {
      const double nus[] = {0.0, 0.3, 0.5};
      ehl_layer_kernel *k = NULL;
      double wr = 0.0, wk = 0.0;
      int rc = ehl_layer_kernel_create(1.0, nus[i], b, &k);
      for (double xi = 0.0; rc == EHL_SUCCESS && xi < 63.9; xi += 1.1e-3) {
        double r = -M_1_PI * log1p(xi * xi) - M_2_PI * ehl_layer_S(k, xi);
        wr = fmax(wr, fabs(ehl_layer_rho_fit(k, xi) - r) / fmax(1.0, fabs(r)));
        if (xi > 0) {
          double kd = ehl_layer_kernel_at(k, xi);
          wk = fmax(wk, fabs(ehl_layer_kernel_fit(k, xi) - kd) /
                            fmax(1.0, fabs(kd)));
        }
      }
      /* both sides round (the log1p, the sum with S, the series): 4 eps */
      ok(rc == EHL_SUCCESS && wr <= 8.9e-16 && wk <= 8.9e-16,
         "%s base, nu = %.1f: the fitted rho within %.1e of the table's, "
         "the fitted K_D within %.1e of ehl_layer_kernel_at (relative to "
         "max(1, |value|), xi = 0 to 64; <= 4 eps)",
         b ? "slip" : "bonded", nus[i], wr, wk);
      ehl_layer_kernel_free(k);
    }
}

/* the fast matrix against the long-double reference and the reference
 * path, D = 1e-3 .. 1e3, h/D = 1e-6 .. 100, three kinds of nodes */
static void fast_matrix(void)
{
  const size_t n = 41;
  const double Ds[] = {1e-3, 1e-2, 0.1, 1, 10, 100, 1e3};
  const double hs[] = {1e-6, 1e-3, 0.1, 3, 100}, nus[] = {0.0, 0.3, 0.5};
  double *x = malloc(n * sizeof *x), *A = malloc(n * n * sizeof *A);
  double *B = malloc(n * n * sizeof *B), *C = malloc(n * n * sizeof *C);
  gsl_integration_glfixed_table *g = gsl_integration_glfixed_table_alloc(16);
  for (int b = 0; b < 2; b++)
    for (int i = 0; i < 3; i++) {
      double worst = 0.0, worst_ref = 0.0, at_D = 0, at_h = 0;
      int all = 1;
      for (int d = 0; d < 7; d++) {
        ehl_layer_kernel *k = NULL;
        all &= ehl_layer_kernel_create(Ds[d], nus[i], b, &k) == EHL_SUCCESS;
        for (int r = 0; k && r < 5; r++)
          for (int kind = 0; kind < 3; kind++) {
            double e, floor;
            test_nodes(kind, n, 0.5 * (double)(n - 1) * hs[r] * Ds[d], x);
            all &= ehl_layer_hat_matrix(k, n, x, A) == EHL_SUCCESS;
            all &= ehl_layer_hat_matrix_reference(k, n, x, C) == EHL_SUCCESS;
            hat_matrix_ld(k, Ds[d], n, x, n, x, g, B);
            floor = fmin(Ds[d], x[n / 2 + 1] - x[n / 2]);
            e = row_error(n, A, B, floor);
            if (e > worst) {
              worst = e;
              at_D = Ds[d];
              at_h = hs[r];
            }
            worst_ref = fmax(worst_ref, row_error(n, C, B, floor));
          }
        ehl_layer_kernel_free(k);
      }
      /* each entry sums up to four parts as large as the row's largest
       * entry, each within a few ulp: 3e-15 = 14 eps */
      ok(all && worst <= 3e-15,
         "%s base, nu = %.1f: hat matrix (41 uniform, cosine, graded nodes, "
         "D = 1e-3 .. 1e3, h/D = 1e-6 .. 100) within %.1e of the long-double "
         "reference, relative to each row's largest entry (worst at D = %g, "
         "h/D = %g; <= 3e-15); the reference path within %.1e",
         b ? "slip" : "bonded", nus[i], worst, at_D, at_h, worst_ref);
    }
  gsl_integration_glfixed_table_free(g);
  free(x);
  free(A);
  free(B);
  free(C);
}

static double seconds(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* nodes uniform in F(x) = asinh x + asinh((x - 1)/0.05) + asinh((x +
 * 1)/0.05) on [-16, 16] (graded.c's map: tails and two edge clusters) */
static void clustered_nodes(size_t n, double *x)
{
  double F0 = -(asinh(16.0) + asinh(17 / 0.05) + asinh(15 / 0.05));
  for (size_t i = 0; i < n; i++) {
    double target = F0 * (1 - 2.0 * (double)i / (double)(n - 1));
    double lo = -16, hi = 16;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * 16; it++) {
      double mid = 0.5 * (lo + hi);
      double F = asinh(mid) + asinh((mid - 1) / 0.05) + asinh((mid + 1) / 0.05);
      if (F < target)
        lo = mid;
      else
        hi = mid;
    }
    x[i] = 0.5 * (lo + hi);
  }
  for (size_t i = 0; i < n / 2; i++)
    x[n - 1 - i] = -x[i];
  if (n % 2)
    x[n / 2] = 0.0;
}

/* (g) the cost against the half-space's closed form on the same nodes,
 * side by side, min of 3: diag lines, no timed assertion */
static void timing(void)
{
  const size_t ns[] = {400, 800, 1600, 3200};
  const double Ds[] = {0.01, 1, 100}, nus[] = {0.3, 0.5};
  diag("n, D, nu: the layer's matrix, the half-space's (ehl_hat_kernel_matrix), ratio; graded nodes on [-16, 16]");
  for (int i = 0; i < 4; i++) {
    size_t n = ns[i];
    double *x = malloc(n * sizeof *x), *K = malloc(n * n * sizeof *K);
    if (!x || !K) {
      free(x);
      free(K);
      continue;
    }
    clustered_nodes(n, x);
    for (int d = 0; d < 3; d++)
      for (int u = 0; u < 2; u++) {
        ehl_layer_kernel *k = NULL;
        double tl = INFINITY, th = INFINITY;
        if (ehl_layer_kernel_create(Ds[d], nus[u], EHL_BASE_BONDED, &k))
          continue;
        for (int rep = 0; rep < 3; rep++) {
          double t0 = seconds();
          ehl_layer_hat_matrix(k, n, x, K);
          tl = fmin(tl, seconds() - t0);
          t0 = seconds();
          ehl_hat_kernel_matrix(n, x, K);
          th = fmin(th, seconds() - t0);
        }
        diag("n = %4zu  D = %-5g nu = %.1f  layer %8.4f s  half-space %8.4f s  ratio %.2f",
             n, Ds[d], nus[u], tl, th, tl / th);
        ehl_layer_kernel_free(k);
      }
    free(x);
    free(K);
  }
}

typedef struct {
  const ehl_layer_kernel *k;
  double xm, a, b;
} bubble_params;

static double bubble_integrand(double s, void *data)
{
  const bubble_params *q = data;
  return s == q->xm ? 0.0
                    : ehl_layer_kernel_at(q->k, q->xm - s) * (s - q->a) *
                          (q->b - s);
}

/* Int K_D(xm - s) (s - a)(b - s) ds over [a, b] by QAGS, cut at xm and
 * into pieces of D (the kernel's scale) */
static double bubble_quadrature(const ehl_layer_kernel *k, double D,
                                double xm, double a, double b,
                                gsl_integration_workspace *w)
{
  bubble_params q = {k, xm, a, b};
  gsl_function F = {bubble_integrand, &q};
  double sum = 0.0, lo = a;
  while (lo < b) {
    double hi = fmin(b, lo + D), r, e;
    if (lo < xm && xm < hi)
      hi = xm;
    if (gsl_integration_qags(&F, lo, hi, 0.0, 1e-13, 1000, w, &r, &e) !=
        GSL_SUCCESS)
      return NAN;
    sum += r;
    lo = hi;
  }
  return sum;
}

/* (f) */
static void quadratic_pressure(void)
{
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
  /* the bubble: intervals of 0.01 D to 3 D, at their own ends, inside
   * the near zone and beyond it */
  {
    const double Ds[3] = {1e-3, 0.1, 10}, widths[4] = {0.01, 0.3, 1, 3};
    const double offsets[5] = {0, 1, 0.5, 2.7, 7.3}; /* xm - a, in D */
    double worst = 0.0, worst_tent = 0.0;
    int all = 1;
    for (int j = 0; j < 3; j++) {
      ehl_layer_kernel *k = NULL;
      double D = Ds[j];
      all &= ehl_layer_kernel_create(D, 0.5, EHL_BASE_BONDED, &k) ==
             EHL_SUCCESS;
      for (int iw = 0; iw < 4 && k; iw++)
        for (int io = 0; io < 5; io++)
          for (int side = -1; side <= 1; side += 2) {
            double H = widths[iw] * D, a = 0.37 * D;
            double xm = side < 0 ? a - offsets[io] * D
                                 : a + H + offsets[io] * D;
            double f = ehl_layer_bubble(k, xm, a, a + H);
            double g = bubble_quadrature(k, D, xm, a, a + H, w);
            double t = ehl_layer_bubble_reference(k, xm, a, a + H, 48);
            /* relative to the bubble's size H^3 max|K| on it */
            double scale = H * H * H * fabs(ehl_layer_kernel_at(k, H));
            scale = fmax(scale, fabs(g));
            worst = fmax(worst, fabs(f - g) / scale);
            worst_tent = fmax(worst_tent, fabs(f - t) / scale);
          }
      ehl_layer_kernel_free(k);
    }
    ok(all && worst <= 1e-13 && worst_tent <= 2e-9,
       "the bubble's deflection (D = 1e-3, 0.1, 10, widths 0.01 D to 3 D): "
       "within %.1e of adaptive quadrature of K_D, %.1e of 48 tents of "
       "exact hats", worst, worst_tent);
  }
  /* the incompressible thin layer, D = 0.02, a Gaussian on uniform nodes
   * dx = 5 D and 2.5 D on [-3, 3], against the hats on nodes of D / 40
   * (whose error, ~ (dx / D)^3 of the deflection, is below 1e-4) at the
   * common nodes; the thin-layer law (4/3) D^3 p'' itself is 1.7e-2 off
   * here (limits() above) */
  {
    const double D = 0.02, dxs[2] = {0.1, 0.05}, dxf = 5e-4;
    const size_t nf = 12001;
    double err_hat[2] = {0, 0}, err_quad[2] = {0, 0}, scale = 0.0, ksum;
    double *pf = malloc(nf * sizeof *pf), *df = malloc(nf * sizeof *df);
    ehl_layer_kernel *k = NULL;
    int all = ehl_layer_kernel_create(D, 0.5, EHL_BASE_BONDED, &k) ==
              EHL_SUCCESS;
    for (size_t i = 0; i < nf; i++) {
      double x = -3 + (double)i * dxf;
      pf[i] = exp(-4 * x * x);
    }
    all &= layer_deflection(D, 0.5, EHL_BASE_BONDED, nf, dxf, pf, df,
                            &ksum) == EHL_SUCCESS;
    for (size_t i = 0; i < nf; i++)
      scale = fmax(scale, fabs(df[i]));
    for (int j = 0; j < 2 && all; j++) {
      size_t n = (size_t)lround(6 / dxs[j]) + 1,
             stride = (size_t)lround(dxs[j] / dxf);
      double *x = malloc(n * sizeof *x), *p = malloc(n * sizeof *p);
      double *Kh = malloc(n * n * sizeof *Kh), *Kq = malloc(n * n * sizeof *Kq);
      double wh = 0.0, wq = 0.0;
      for (size_t i = 0; i < n; i++) {
        x[i] = -3 + (double)i * dxs[j];
        p[i] = exp(-4 * x[i] * x[i]);
      }
      all &= ehl_layer_hat_matrix(k, n, x, Kh) == EHL_SUCCESS &&
             ehl_layer_quadratic_matrix(k, n, x, Kq) == EHL_SUCCESS;
      for (size_t m = 0; m < n; m++) {
        double dh = 0.0, dq = 0.0, ref = df[m * stride], terms = 0.0;
        for (size_t i = 0; i < n; i++) {
          dh += Kh[m * n + i] * p[i];
          dq += Kq[m * n + i] * p[i];
          terms += fabs(Kq[m * n + i] * p[i]);
        }
        wh = fmax(wh, fabs(dh - ref));
        wq = fmax(wq, fabs(dq - ref));
        /* the deflection at a point, as the matrix row at a node: the same
         * terms summed in another order (a node's entry gathers several
         * intervals' shares), so to the round-off of the sum, whose terms
         * cancel ~100x here (8 eps of Sum |K p|; it was 1e-14 of the
         * largest deflection, below that round-off: 1.3e-18 against
         * 1e-18 once the bubble came with the hats) */
        if (m == n / 2 + 3)
          all &= fabs(ehl_layer_quadratic_deflection_at(k, n, x, p, x[m]) -
                      dq) <= 8 * DBL_EPSILON * terms;
      }
      err_hat[j] = wh / scale;
      err_quad[j] = wq / scale;
      free(x);
      free(p);
      free(Kh);
      free(Kq);
    }
    ehl_layer_kernel_free(k);
    free(pf);
    free(df);
    ok(all && err_hat[0] >= 0.5 && err_hat[1] >= 0.1 &&
           err_quad[0] <= 0.05 && err_quad[0] / err_quad[1] >= 3,
       "Gaussian pressure, nu = 1/2, D = 0.02 on nodes of 5 D and 2.5 D, "
       "against hats on D / 40: deflection off by %.2f and %.2f of its "
       "largest with hats, %.1e and %.1e (ratio %.1f: second order or better) "
       "piecewise quadratic", err_hat[0], err_hat[1], err_quad[0],
       err_quad[1], err_quad[0] / err_quad[1]);
  }
  gsl_integration_workspace_free(w);
}

int main(void)
{
  gsl_set_error_handler_off(); /* the quadratures report by status */
  transfer_limits();
  kernel_values();
  compliance();
  limits();
  hat_matrix();
  fits();
  fast_matrix();
  quadratic_pressure();
  timing();
  return tap_done();
}
