/* layer.c -- the elastic layer's transfer function T, its kernel K_D and
 * the exact coefficients of piecewise-linear hats under it (layer.h).
 *
 * K_D = (2/pi) ln|x| - (1/pi) ln(x^2 + D^2) - (2/pi) S(|x| / D): the first
 * two parts have closed-form hat integrals (the second is the first at the
 * complex point x + iD: Int ln|z - s| over a linear piece is Re of the
 * same primitive, and z - s never crosses the branch cut), the third is
 * smooth on the scale D and is integrated by Gauss-Legendre (GSL's
 * glfixed: 3 or 5 points on an interval narrow against D, else panels of
 * width D/2 with 16; far below 1e-15 for an analytic S with singularities
 * about 1 from the real axis).  One rule (interval_pair) gives the uniform
 * grid's Toeplitz row, the graded grid's matrix and the deflection at a
 * point.
 * S itself comes from GSL's QAWF (the Fourier integral over [0, inf)) at
 * the nodes of Chebyshev series of GSL on pieces of width 1 of [0,
 * EHL_LAYER_XI_MAX]. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_chebyshev.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "ehl.h"
#include "layer.h"
#include "solver_impl.h" /* ehl_hat_integrals */

enum { PIECES = 60, CHEB_ORDER = 24, QUAD_LIMIT = 400, GL_POINTS = 16 };

static const double ONE_OVER_PI = 0.31830988618379067153776752674503;
static const double TWO_OVER_PI = 0.63661977236758134307553505349006;

/* sinh x - x, without the cancellation of small x */
static double sinh_minus(double x)
{
  if (fabs(x) < 0.5) {
    double x2 = x * x, term = x * x2 / 6, sum = 0.0;
    for (int k = 4; term != 0 && fabs(term) > 1e-18 * fabs(sum); k += 2) {
      sum += term;
      term *= x2 / ((double)k * (k + 1));
    }
    return sum;
  }
  return sinh(x) - x;
}

double ehl_layer_transfer(double t, double nu, ehl_layer_base base)
{
  double E, num, den;
  if (!(t > 0))
    return 0.0;
  E = exp(-2 * t); /* sinh and cosh over e^(2t): no overflow */
  if (base == EHL_BASE_SLIP) {
    double em = -expm1(-2 * t);
    return em * em / (-expm1(-4 * t) + 4 * t * E);
  }
  {
    double kappa = 3 - 4 * nu, c0 = (1 - 2 * nu) * (1 - 2 * nu) +
                                    4 * (1 - nu) * (1 - nu);
    /* kappa (1 - E^2) - 4 t E, as (kappa - 1)(1 - E^2) + 2E (sinh 2t - 2t):
     * at nu = 1/2 it is 8 t^3 / 3 + ... */
    num = (kappa - 1) * -expm1(-4 * t) +
          (t < 20 ? 2 * E * sinh_minus(2 * t) : 1 - 4 * t * E);
    den = kappa * (1 + E * E) + 2 * E * (2 * t * t + c0);
  }
  return num / den;
}

typedef struct {
  double nu, xi; /* xi: the cosine's frequency, for the plain quadrature */
  ehl_layer_base base;
} g_params;

/* g(u) = (T(u) - 1 + e^-u) / u, finite at 0: T'(0) - 1 */
static double g_of(double u, void *data)
{
  const g_params *p = data;
  if (u < 1e-12)
    return (p->base == EHL_BASE_SLIP
                ? 0.5
                : (1 - 2 * p->nu) / (2 * (1 - p->nu) * (1 - p->nu))) -
           1.0 + 0.5 * u;
  return (ehl_layer_transfer(u, p->nu, p->base) + expm1(-u)) / u;
}

static double g_cos(double u, void *data)
{
  const g_params *p = data;
  return g_of(u, data) * cos(p->xi * u);
}

double ehl_layer_S_direct(double xi, double nu, ehl_layer_base base)
{
  g_params gp = {nu, fabs(xi), base};
  gsl_function F = {g_of, &gp}, Fc = {g_cos, &gp};
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(QUAD_LIMIT);
  gsl_integration_workspace *wc = gsl_integration_workspace_alloc(QUAD_LIMIT);
  gsl_integration_qawo_table *tab = NULL;
  double result = NAN, err;
  int status = GSL_ENOMEM;
  xi = fabs(xi);
  if (w && wc) {
    if (xi < 1) {
      /* a cycle longer than g's decay: QAWF's cycle extrapolation failed
       * there (nu = 1/2, xi < 0.4), the plain quadrature does not */
      status = gsl_integration_qagiu(&Fc, 0.0, 1e-15, 1e-13, QUAD_LIMIT, w,
                                     &result, &err);
    } else if ((tab = gsl_integration_qawo_table_alloc(xi, 1.0,
                                                       GSL_INTEG_COSINE,
                                                       50)) != NULL) {
      status = gsl_integration_qawf(&F, 0.0, 1e-15, QUAD_LIMIT, w, wc, tab,
                                    &result, &err);
    }
  }
  if (tab)
    gsl_integration_qawo_table_free(tab);
  gsl_integration_workspace_free(w);
  gsl_integration_workspace_free(wc);
  /* GSL_EROUND: the tolerance is below what rounding allows, the result
   * is as good as it gets */
  return status == GSL_SUCCESS || status == GSL_EROUND ? result : NAN;
}

/* the Gauss-Legendre tables of the S part: few points where the piece is
 * narrow against D (S analytic within about D of the axis: the error of m
 * points ~ (H / 2D)^(2m), below 1e-18 for m = 3 at H < D/100 and m = 5 at
 * H < D/10), else panels of width D/2 with 16 */
typedef struct {
  gsl_integration_glfixed_table *g3, *g5, *g16;
} gl_tables;

struct ehl_layer_kernel {
  double D, nu;
  ehl_layer_base base;
  gsl_cheb_series *piece[PIECES];
  gl_tables gl; /* made once: the hat integrals run per matrix entry */
};

typedef struct {
  double nu;
  ehl_layer_base base;
  int failed;
} s_params;

static double s_of(double xi, void *data)
{
  s_params *p = data;
  double v = ehl_layer_S_direct(xi, p->nu, p->base);
  if (!isfinite(v)) {
    p->failed = 1;
    return 0.0;
  }
  return v;
}

void ehl_layer_kernel_free(ehl_layer_kernel *k)
{
  if (!k)
    return;
  for (int i = 0; i < PIECES; i++)
    if (k->piece[i])
      gsl_cheb_free(k->piece[i]);
  if (k->gl.g3)
    gsl_integration_glfixed_table_free(k->gl.g3);
  if (k->gl.g5)
    gsl_integration_glfixed_table_free(k->gl.g5);
  if (k->gl.g16)
    gsl_integration_glfixed_table_free(k->gl.g16);
  free(k);
}

int ehl_layer_kernel_create(double D, double nu, ehl_layer_base base,
                            ehl_layer_kernel **out)
{
  ehl_layer_kernel *k;
  s_params sp = {nu, base, 0};
  gsl_function F = {s_of, &sp};
  const double width = EHL_LAYER_XI_MAX / PIECES;
  if (!out)
    return EHL_EINVAL;
  *out = NULL;
  if (!(D > 0) || !isfinite(D) || !(nu >= 0 && nu <= 0.5) ||
      (base != EHL_BASE_BONDED && base != EHL_BASE_SLIP))
    return EHL_EINVAL;
  if (!(k = calloc(1, sizeof *k)))
    return EHL_ENOMEM;
  k->D = D;
  k->nu = nu;
  k->base = base;
  k->gl.g3 = gsl_integration_glfixed_table_alloc(3);
  k->gl.g5 = gsl_integration_glfixed_table_alloc(5);
  k->gl.g16 = gsl_integration_glfixed_table_alloc(GL_POINTS);
  if (!k->gl.g3 || !k->gl.g5 || !k->gl.g16) {
    ehl_layer_kernel_free(k);
    return EHL_ENOMEM;
  }
  for (int i = 0; i < PIECES; i++) {
    if (!(k->piece[i] = gsl_cheb_alloc(CHEB_ORDER))) {
      ehl_layer_kernel_free(k);
      return EHL_ENOMEM;
    }
    gsl_cheb_init(k->piece[i], &F, i * width, (i + 1) * width);
  }
  if (sp.failed) {
    ehl_layer_kernel_free(k);
    return EHL_EEXTERNAL;
  }
  *out = k;
  return EHL_SUCCESS;
}

double ehl_layer_S(const ehl_layer_kernel *k, double xi)
{
  int i;
  xi = fabs(xi);
  if (xi >= EHL_LAYER_XI_MAX)
    return -0.5 * log1p(1 / (xi * xi)); /* K_D = 0 out there */
  i = (int)(xi / (EHL_LAYER_XI_MAX / PIECES));
  if (i >= PIECES)
    i = PIECES - 1;
  return gsl_cheb_eval(k->piece[i], xi);
}

double ehl_layer_kernel_at(const ehl_layer_kernel *k, double x)
{
  double xi = fabs(x) / k->D;
  if (xi >= EHL_LAYER_XI_MAX)
    return 0.0;
  return -ONE_OVER_PI * log1p(1 / (xi * xi)) -
         TWO_OVER_PI * ehl_layer_S(k, xi);
}

/* Int_0^1 ln|xi - tau| {1, tau} dtau at complex xi off [0, 1]: the hat
 * primitives of graded.c with complex logarithms, and the series in 1/xi
 * far away, where the closed form cancels */
static void hat_integrals_complex(double complex xi, double *g0, double *g1)
{
  if (cabs(xi) >= 16) {
    double complex r = 1 / xi, s0 = 0, s1 = 0, la = clog(xi);
    for (int j = 24; j >= 1; j--) {
      s0 = (s0 + 1.0 / ((double)j * (j + 1))) * r;
      s1 = (s1 + 1.0 / ((double)j * (j + 1) * (j + 2))) * r;
    }
    *g0 = creal(la - s0);
    *g1 = *g0 - creal(0.5 * la - s1); /* G1 = G0 - (G0 - G1) */
    return;
  }
  {
    double complex l0 = clog(xi), l1 = clog(xi - 1);
    *g0 = creal(xi * l0 - (xi - 1) * l1) - 1;
    *g1 = creal(0.5 * (xi * xi * l0 - (xi * xi - 1) * l1) - (2 * xi + 1) / 4);
  }
}

/* Int over [a, a + H] of f(xm - s) times the hat piece that rises (rise =
 * 1: (s - a)/H) or falls (rise = 0) on it, for f = ln|.| at distance D off
 * the axis (closed form, as ln|z - s| with z = xm + iD) */
static double offaxis_piece(double xm, double D, double a, double H, int rise)
{
  double g0, g1;
  double complex xi = (xm - a + I * D) / H;
  hat_integrals_complex(xi, &g0, &g1);
  /* Int ln|z - s| tau ds = H (ln H / 2 + G1), Int ... (1 - tau) = H (ln
   * H / 2 + G0 - G1) */
  return H * (0.5 * log(H) + (rise ? g1 : g0 - g1));
}

typedef struct {
  const ehl_layer_kernel *k;
  double xm, a, H;
  int rise;
} s_piece;

static double s_integrand(double s, void *data)
{
  const s_piece *q = data;
  double tau = (s - q->a) / q->H;
  return ehl_layer_S(q->k, (q->xm - s) / q->k->D) * (q->rise ? tau : 1 - tau);
}

/* Int over [a, a + H] of S(|xm - s| / D) times the hat piece: panels of
 * width <= D / 2 where S varies (|xm - s| < XI_MAX D), and of width <= a
 * tenth of the distance beyond, where S = -ln(1 + D^2/x^2) / 2 varies on
 * the scale x */
static double s_piece_integral(const ehl_layer_kernel *k, double xm,
                               double a, double H, int rise)
{
  s_piece q = {k, xm, a, H, rise};
  gsl_function F = {s_integrand, &q};
  const gl_tables *gl = &k->gl;
  double s = a, end = a + H, sum = 0.0, D = k->D;
  if (H < 0.01 * D)
    return gsl_integration_glfixed(&F, a, end, gl->g3);
  if (H < 0.1 * D)
    return gsl_integration_glfixed(&F, a, end, gl->g5);
  while (s < end) {
    double dist = fmin(fabs(xm - s), fabs(xm - end));
    double step = dist < EHL_LAYER_XI_MAX * D ? 0.5 * D
                                              : fmax(0.5 * D, 0.1 * dist);
    double b = fmin(end, s + step);
    /* a panel ends at xm: S is even and analytic, but its table is a
     * series on xi >= 0, read at |xm - s| */
    if (s < xm && b > xm)
      b = xm;
    sum += gsl_integration_glfixed(&F, s, b, gl->g16);
    s = b;
  }
  return sum;
}


/* Interval [x_e, x_e + H]'s share of the deflection at xm: *fall to the
 * hat of x_e, *rise to that of x_e + H (all three parts of K_D); 0 beyond
 * XI_MAX D, where K_D vanishes */
static void interval_pair(const ehl_layer_kernel *k, double xm, double xe,
                          double H, double *fall, double *rise)
{
  double g0, g01, half_ln = 0.5 * log(H);
  double dist = xm < xe ? xe - xm : xm > xe + H ? xm - xe - H : 0.0;
  *fall = *rise = 0.0;
  if (dist > EHL_LAYER_XI_MAX * k->D)
    return;
  ehl_hat_integrals((xm - xe) / H, &g0, &g01); /* (2/pi) ln|x| */
  *fall = TWO_OVER_PI * H * (half_ln + g01);
  *rise = TWO_OVER_PI * H * (half_ln + g0 - g01);
  *fall -= TWO_OVER_PI * offaxis_piece(xm, k->D, xe, H, 0);
  *rise -= TWO_OVER_PI * offaxis_piece(xm, k->D, xe, H, 1);
  *fall -= TWO_OVER_PI * s_piece_integral(k, xm, xe, H, 0);
  *rise -= TWO_OVER_PI * s_piece_integral(k, xm, xe, H, 1);
}

int ehl_layer_influence(const ehl_layer_kernel *k, size_t n, double dx,
                        double *K)
{
  /* hat_0 rises on [-dx, 0] and falls on [0, dx] */
  for (size_t m = 0; m < n; m++) {
    double xm = (double)m * dx, fall, rise, unused;
    interval_pair(k, xm, -dx, dx, &unused, &rise);
    interval_pair(k, xm, 0.0, dx, &fall, &unused);
    K[m] = rise + fall;
  }
  return EHL_SUCCESS;
}

int ehl_layer_hat_matrix(const ehl_layer_kernel *k, size_t n, const double *x,
                         double *kmat)
{
  for (size_t m = 0; m < n; m++) {
    double *row = kmat + m * n;
    for (size_t j = 0; j < n; j++)
      row[j] = 0.0;
    for (size_t e = 0; e + 1 < n; e++) {
      double fall, rise;
      interval_pair(k, x[m], x[e], x[e + 1] - x[e], &fall, &rise);
      row[e] += fall;
      row[e + 1] += rise;
    }
  }
  return EHL_SUCCESS;
}

double ehl_layer_deflection_at(const ehl_layer_kernel *k, size_t n,
                               const double *x, const double *p, double xq)
{
  long double sum = 0.0L;
  for (size_t e = 0; e + 1 < n; e++) {
    double fall, rise;
    interval_pair(k, xq, x[e], x[e + 1] - x[e], &fall, &rise);
    sum += (long double)fall * p[e] + (long double)rise * p[e + 1];
  }
  return (double)sum;
}
