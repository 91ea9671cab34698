/* layer.c -- the elastic layer's transfer function T, its kernel K_D and
 * the exact coefficients of piecewise-linear hats under it (layer.h).
 *
 * K_D = (2/pi) ln|x| - (1/pi) ln(x^2 + D^2) - (2/pi) S(|x| / D).  S comes
 * from GSL's QAWF (the Fourier integral over [0, inf)) at the nodes of
 * Chebyshev series of GSL on pieces of width 1 of [0, EHL_LAYER_XI_MAX],
 * made once per (nu, base) in the process: S does not depend on D.
 *
 * The hat coefficients (one rule, interval_share, for the uniform grid's
 * Toeplitz row, the graded grid's matrix and the deflection at a point):
 * only the part of an interval within XI_MAX D of x_m counts (K_D is 0
 * beyond).  Within NEAR D of x_m, K_D = (2/pi) ln(|x| / D) + rho(|x| / D)
 * with rho = -(1/pi) ln(1 + xi^2) - (2/pi) S: the log in closed form (the
 * hat primitives of graded.c), rho by Gauss-Legendre; farther out K_D =
 * kappa(|x| / D) is smooth and goes to Gauss-Legendre whole.  rho and kappa
 * are read from short local series (degree 10 on pieces of width 1/8 in xi)
 * fitted to the Chebyshev table of S.  rho is analytic in |Im xi| < 2 (the
 * log(1 + xi^2) of S cancels the off-axis log; T - 1 ~ u^2 e^(-2u) leaves
 * singular points at xi = +-2i), kappa also at xi = 0 (the log), so on a
 * panel of width w <= 1.14 D the error of q points is below (w/(4D))^(2q),
 * held under 2e-18 by choosing q from w/D (2 points up to w = 1.5e-4 D, 16
 * up to 1.14 D); wider pieces are split.  The reference path keeps the
 * first method: the off-axis log by complex-log primitives and S by
 * Gauss-Legendre on the whole interval. */
#include <complex.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>

#include <gsl/gsl_chebyshev.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "ehl.h"
#include "layer.h"
#include "solver_impl.h" /* ehl_hat_integrals */

enum { PIECES = 60, CHEB_ORDER = 24, QUAD_LIMIT = 400, GL_POINTS = 16 };

/* the fitted series: pieces of width 1/FIT_PER_UNIT on [0, FIT_END]
 * (beyond XI_MAX too, for rounding at the window's edge), FIT_TERMS
 * monomial coefficients in u in [-1, 1]: for a function analytic within
 * 2 of the piece the first term left out is ~ 32^-11 = 3e-17; degree 8
 * left 4 ulp at nu = 1/2 (the table's own 1e-15 ripple), degree 10 follows
 * the table to rounding (t-layer) */
enum { FIT_PER_UNIT = 8, FIT_END = 64, FIT_PIECES = FIT_PER_UNIT * FIT_END,
       FIT_TERMS = 11 };

/* kappa replaces ln + rho from NEAR D on: beyond the log's singularity at
 * 0, at the distance of rho's own (+-2i) */
#define NEAR 2.0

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

/* the Gauss-Legendre tables of the reference path's S part: few points
 * where the piece is narrow against D (S analytic within about D of the
 * axis: the error of m points ~ (H / 2D)^(2m), below 1e-18 for m = 3 at H
 * < D/100 and m = 5 at H < D/10), else panels of width D/2 with 16 */
typedef struct {
  gsl_integration_glfixed_table *g3, *g5, *g16;
} gl_tables;

/* everything that depends on (nu, base) alone: made once, then read-only */
typedef struct {
  double nu;
  ehl_layer_base base;
  gsl_cheb_series *piece[PIECES];
  gl_tables gl;
  double rho[FIT_PIECES][FIT_TERMS];   /* rho(xi), pieces from 0        */
  double kappa[FIT_PIECES][FIT_TERMS]; /* K_D(D xi), pieces from NEAR  */
} layer_tables;

struct ehl_layer_kernel {
  double D, inv_D, nu;
  ehl_layer_base base;
  const layer_tables *t;
  layer_tables *owned; /* made for this kernel alone (the cache was full) */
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

static double table_S(const layer_tables *t, double xi)
{
  int i;
  xi = fabs(xi);
  if (xi >= EHL_LAYER_XI_MAX)
    return -0.5 * log1p(1 / (xi * xi)); /* K_D = 0 out there */
  i = (int)(xi / (EHL_LAYER_XI_MAX / PIECES));
  if (i >= PIECES)
    i = PIECES - 1;
  return gsl_cheb_eval(t->piece[i], xi);
}

/* rho and kappa at xi >= 0 from the Chebyshev table (kappa = 0 beyond
 * XI_MAX, where S's continuation cancels the logs exactly) */
static double rho_table(const layer_tables *t, double xi)
{
  return -ONE_OVER_PI * log1p(xi * xi) - TWO_OVER_PI * table_S(t, xi);
}

static double kappa_table(const layer_tables *t, double xi)
{
  return -ONE_OVER_PI * log1p(1 / (xi * xi)) - TWO_OVER_PI * table_S(t, xi);
}

/* the interpolant of f at FIT_TERMS Chebyshev points of [lo, hi], as
 * monomials in u = (2 xi - lo - hi) / (hi - lo) (in long double: the
 * conversion's sums of T_k's coefficients, up to 2^7, stay exact) */
static void fit_piece(double (*f)(const layer_tables *, double),
                      const layer_tables *t, double lo, double hi,
                      double *coef)
{
  const long double pi = 3.141592653589793238462643383279502884L;
  const int n = FIT_TERMS;
  long double fv[FIT_TERMS], a[FIT_TERMS], T[FIT_TERMS][FIT_TERMS] = {{0}};
  for (int j = 0; j < n; j++) {
    long double u = cosl(pi * (j + 0.5L) / n);
    fv[j] = f(t, 0.5 * (lo + hi) + 0.5 * (hi - lo) * (double)u);
  }
  for (int k = 0; k < n; k++) {
    long double sum = 0.0L;
    for (int j = 0; j < n; j++)
      sum += fv[j] * cosl(pi * k * (j + 0.5L) / n);
    a[k] = (k ? 2.0L : 1.0L) * sum / n;
  }
  T[0][0] = 1.0L;
  T[1][1] = 1.0L;
  for (int k = 2; k < n; k++)
    for (int j = 0; j <= k; j++)
      T[k][j] = (j ? 2 * T[k - 1][j - 1] : 0.0L) - T[k - 2][j];
  for (int j = 0; j < n; j++) {
    long double c = 0.0L;
    for (int k = j; k < n; k++)
      c += a[k] * T[k][j];
    coef[j] = (double)c;
  }
}

static void tables_free(layer_tables *t)
{
  if (!t)
    return;
  for (int i = 0; i < PIECES; i++)
    if (t->piece[i])
      gsl_cheb_free(t->piece[i]);
  if (t->gl.g3)
    gsl_integration_glfixed_table_free(t->gl.g3);
  if (t->gl.g5)
    gsl_integration_glfixed_table_free(t->gl.g5);
  if (t->gl.g16)
    gsl_integration_glfixed_table_free(t->gl.g16);
  free(t);
}

typedef struct {
  layer_tables *t;
  int failed[PIECES];
} tables_job;

/* one Chebyshev piece of S: 25 QAWF integrals, 5 ms */
static void piece_init(size_t i, void *data)
{
  tables_job *job = data;
  const double width = EHL_LAYER_XI_MAX / PIECES;
  s_params sp = {job->t->nu, job->t->base, 0};
  gsl_function F = {s_of, &sp};
  gsl_cheb_init(job->t->piece[i], &F, (double)i * width,
                (double)(i + 1) * width);
  job->failed[i] = sp.failed;
}

/* S's pieces on the cores (0.34 s on one at nu = 0.3), then the fits */
static int tables_make(double nu, ehl_layer_base base, layer_tables **out)
{
  tables_job job = {NULL, {0}};
  layer_tables *t = calloc(1, sizeof *t);
  int ok = t != NULL;
  *out = NULL;
  if (!ok)
    return EHL_ENOMEM;
  t->nu = nu;
  t->base = base;
  t->gl.g3 = gsl_integration_glfixed_table_alloc(3);
  t->gl.g5 = gsl_integration_glfixed_table_alloc(5);
  t->gl.g16 = gsl_integration_glfixed_table_alloc(GL_POINTS);
  ok = t->gl.g3 && t->gl.g5 && t->gl.g16;
  for (int i = 0; ok && i < PIECES; i++)
    ok = (t->piece[i] = gsl_cheb_alloc(CHEB_ORDER)) != NULL;
  if (!ok) {
    tables_free(t);
    return EHL_ENOMEM;
  }
  job.t = t;
  {
    /* QAWF reports GSL_EROUND where its tolerance is below rounding, which
     * S_direct takes as the answer: GSL's default handler would abort the
     * caller's program on it, so it is off while the pieces are made (the
     * caller's handler is back after; ehl.h) */
    gsl_error_handler_t *caller = gsl_set_error_handler_off();
    ehl_parallel_map(PIECES, 0, piece_init, NULL, &job);
    gsl_set_error_handler(caller);
  }
  for (int i = 0; i < PIECES; i++)
    if (job.failed[i]) {
      tables_free(t);
      return EHL_EEXTERNAL;
    }
  for (int i = 0; i < FIT_PIECES; i++) {
    double lo = (double)i / FIT_PER_UNIT, hi = (double)(i + 1) / FIT_PER_UNIT;
    fit_piece(rho_table, t, lo, hi, t->rho[i]);
    if (lo >= 1.0) /* from xi = 1: rounding at NEAR stays on a fit */
      fit_piece(kappa_table, t, lo, hi, t->kappa[i]);
  }
  *out = t;
  return EHL_SUCCESS;
}

/* The process keeps the tables of the first CACHE_SLOTS (nu, base) pairs
 * until it exits (a solver per sweep point would otherwise pay 0.2 s
 * each); made under the lock, read-only once published. */
static int rules_ready;
static int rules_init(void);

enum { CACHE_SLOTS = 16 };
static pthread_mutex_t cache_lock = PTHREAD_MUTEX_INITIALIZER;
static layer_tables *cache[CACHE_SLOTS];

static int tables_get(double nu, ehl_layer_base base, const layer_tables **t,
                      layer_tables **owned)
{
  int status = EHL_SUCCESS, slot = -1;
  *t = NULL;
  *owned = NULL;
  pthread_mutex_lock(&cache_lock);
  for (int i = 0; i < CACHE_SLOTS && !*t; i++) {
    if (cache[i] && cache[i]->nu == nu && cache[i]->base == base)
      *t = cache[i];
    else if (!cache[i] && slot < 0)
      slot = i;
  }
  if (!rules_ready)
    status = rules_init();
  if (!*t && status == EHL_SUCCESS) {
    layer_tables *made = NULL;
    status = tables_make(nu, base, &made);
    if (status == EHL_SUCCESS && slot >= 0)
      cache[slot] = made;
    else if (status == EHL_SUCCESS)
      *owned = made;
    *t = made;
  }
  pthread_mutex_unlock(&cache_lock);
  return status;
}

void ehl_layer_kernel_free(ehl_layer_kernel *k)
{
  if (!k)
    return;
  tables_free(k->owned);
  free(k);
}

int ehl_layer_kernel_create(double D, double nu, ehl_layer_base base,
                            ehl_layer_kernel **out)
{
  ehl_layer_kernel *k;
  int status;
  if (!out)
    return EHL_EINVAL;
  *out = NULL;
  if (!(D > 0) || !isfinite(D) || !(nu >= 0 && nu <= 0.5) ||
      (base != EHL_BASE_BONDED && base != EHL_BASE_SLIP))
    return EHL_EINVAL;
  if (!(k = calloc(1, sizeof *k)))
    return EHL_ENOMEM;
  k->D = D;
  k->inv_D = 1 / D;
  k->nu = nu;
  k->base = base;
  if ((status = tables_get(nu, base, &k->t, &k->owned)) != EHL_SUCCESS) {
    free(k);
    return status;
  }
  *out = k;
  return EHL_SUCCESS;
}

double ehl_layer_S(const ehl_layer_kernel *k, double xi)
{
  return table_S(k->t, xi);
}

double ehl_layer_kernel_at(const ehl_layer_kernel *k, double x)
{
  double xi = fabs(x) / k->D;
  if (xi >= EHL_LAYER_XI_MAX)
    return 0.0;
  return -ONE_OVER_PI * log1p(1 / (xi * xi)) -
         TWO_OVER_PI * ehl_layer_S(k, xi);
}

/* a fitted series at xi in [0, FIT_END) (Horner in u in [-1, 1]) */
static inline double fit_eval(const double (*c)[FIT_TERMS], double xi)
{
  double y = xi * FIT_PER_UNIT, u, r;
  int i = (int)y;
  const double *a;
  if (i >= FIT_PIECES)
    i = FIT_PIECES - 1;
  a = c[i];
  u = 2 * (y - i) - 1;
  r = a[FIT_TERMS - 1];
  for (int j = FIT_TERMS - 2; j >= 0; j--)
    r = r * u + a[j];
  return r;
}

double ehl_layer_rho_fit(const ehl_layer_kernel *k, double xi)
{
  return fit_eval(k->t->rho, fabs(xi));
}

double ehl_layer_kernel_fit(const ehl_layer_kernel *k, double x)
{
  double xi = fabs(x) * k->inv_D;
  if (xi >= EHL_LAYER_XI_MAX)
    return 0.0;
  return xi >= NEAR ? fit_eval(k->t->kappa, xi)
                    : TWO_OVER_PI * log(xi) + fit_eval(k->t->rho, xi);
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
  const gl_tables *gl = &k->t->gl;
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


/* The reference rule: interval [x_e, x_e + H]'s share of the deflection at
 * xm, *fall to the hat of x_e, *rise to that of x_e + H (all three parts of
 * K_D over the whole interval); 0 beyond XI_MAX D, where K_D vanishes */
static void interval_pair_reference(const ehl_layer_kernel *k, double xm, double xe,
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

int ehl_layer_hat_matrix_reference(const ehl_layer_kernel *k, size_t n,
                                   const double *x, double *kmat)
{
  for (size_t m = 0; m < n; m++) {
    double *row = kmat + m * n;
    for (size_t j = 0; j < n; j++)
      row[j] = 0.0;
    for (size_t e = 0; e + 1 < n; e++) {
      double fall, rise;
      interval_pair_reference(k, x[m], x[e], x[e + 1] - x[e], &fall, &rise);
      row[e] += fall;
      row[e + 1] += rise;
    }
  }
  return EHL_SUCCESS;
}


/* ---- the fast rule ------------------------------------------------- */

/* Gauss-Legendre rules on [0, 1]: nodes, the weights times the falling
 * and the rising hat piece, and the panel width (in D) up to which each
 * keeps (w / 4D)^(2q) below 2e-18 (q = 2: 1.5e-4 D, 3: 4.5e-3, 4: 0.024,
 * 6: 0.14, 8: 0.32, 16: 1.14) */
enum { RULES = 9, RULE_MAX = 16 };
static const int rule_points[RULES] = {2, 3, 4, 5, 6, 8, 10, 12, 16};
static double rule_tau[RULES][RULE_MAX], rule_wf[RULES][RULE_MAX],
    rule_wr[RULES][RULE_MAX], rule_width[RULES];
static int rules_init(void)
{
  for (int r = 0; r < RULES; r++) {
    int q = rule_points[r];
    gsl_integration_glfixed_table *g = gsl_integration_glfixed_table_alloc(q);
    if (!g)
      return EHL_ENOMEM;
    for (int i = 0; i < q; i++) {
      double tau, w;
      gsl_integration_glfixed_point(0.0, 1.0, (size_t)i, &tau, &w, g);
      rule_tau[r][i] = tau;
      rule_wf[r][i] = w * (1 - tau);
      rule_wr[r][i] = w * tau;
    }
    gsl_integration_glfixed_table_free(g);
    rule_width[r] = 4 * pow(2e-18, 1.0 / (2 * q));
  }
  rules_ready = 1;
  return EHL_SUCCESS;
}

/* the rule for a panel w_D = w / D wide (w_D <= rule_width[RULES - 1]) */
static inline int rule_for(double w_D)
{
  int r = 0;
  while (r < RULES - 1 && w_D > rule_width[r])
    r++;
  return r;
}

/* Int over [p0, p1] of f(|xm - s| / D) times (p1 - s) / L and (s - p0) /
 * L, L = p1 - p0, f a fitted series, by rule r; the points placed from
 * d0 = xm - p0, not from s (with |xm| >> D, xm - s would carry the
 * rounding of xm: 1e-14 of D at |xm| = 1000 D) */
static inline void gauss_pair(const double (*c)[FIT_TERMS], double d0,
                              double L, double inv_D, int r, double *F,
                              double *R)
{
  double sf = 0.0, sr = 0.0;
  for (int i = 0; i < rule_points[r]; i++) {
    double v = fit_eval(c, fabs(d0 - L * rule_tau[r][i]) * inv_D);
    sf += rule_wf[r][i] * v;
    sr += rule_wr[r][i] * v;
  }
  *F = L * sf;
  *R = L * sr;
}

/* the same for (2/pi) ln(|xm - s| / D), in closed form */
static inline void log_pair(double xm, double inv_D, double p0, double p1,
                            double *F, double *R)
{
  double L = p1 - p0, g0, g01, half_ln = 0.5 * log(L * inv_D);
  ehl_hat_integrals((xm - p0) / L, &g0, &g01);
  *F = TWO_OVER_PI * L * (half_ln + g01);
  *R = TWO_OVER_PI * L * (half_ln + g0 - g01);
}

/* a panel [p0, p1] of interval [a, b]: the panel's own linear pieces F, R
 * as shares of the interval's falling and rising hat pieces (exactly F
 * and R for the whole interval) */
static inline void add_panel(double a, double b, double p0, double p1,
                             double F, double R, double *fall, double *rise)
{
  double H = b - a;
  *fall += (b - p0) / H * F + (b - p1) / H * R;
  *rise += (p0 - a) / H * F + (p1 - a) / H * R;
}

/* A panel's F and R with the bubble's third moment M2 = Int f tau^2 ds of
 * the same points (F + R and R are its M0 and M1), so that the bubble
 * (s - a)(b - s) of the interval comes with its hats: in the panel's tau,
 * -(u + L tau)(v + L tau), u = p0 - a, v = p0 - b */
static inline void gauss_triple(const double (*c)[FIT_TERMS], double d0,
                                double L, double inv_D, int r, double *F,
                                double *R, double *M2)
{
  double sf = 0.0, sr = 0.0, s2 = 0.0;
  for (int i = 0; i < rule_points[r]; i++) {
    double v = fit_eval(c, fabs(d0 - L * rule_tau[r][i]) * inv_D);
    sf += rule_wf[r][i] * v;
    sr += rule_wr[r][i] * v;
    s2 += rule_wr[r][i] * rule_tau[r][i] * v;
  }
  *F = L * sf;
  *R = L * sr;
  *M2 = L * s2;
}

static double hat_g2(double xi);

static inline void log_triple(double xm, double inv_D, double p0, double p1,
                              double *F, double *R, double *M2)
{
  double L = p1 - p0, xi = (xm - p0) / L, lnL = log(L * inv_D);
  log_pair(xm, inv_D, p0, p1, F, R);
  *M2 = TWO_OVER_PI * L * (lnL / 3 + hat_g2(xi));
}

static inline void add_bubble(double a, double b, double p0, double p1,
                              double F, double R, double M2, double *bub)
{
  double u = p0 - a, v = p0 - b, L = p1 - p0;
  *bub += -u * v * (F + R) - L * (u + v) * R - L * L * M2;
}

/* one panel of rule r of the series c: its hat shares, and its bubble's
 * if bub */
static inline void series_panel(const double (*c)[FIT_TERMS], double xm,
                                double a, double b, double p0, double p1,
                                double inv_D, int r, double *fall,
                                double *rise, double *bub)
{
  double F, R, M2;
  if (bub) {
    gauss_triple(c, xm - p0, p1 - p0, inv_D, r, &F, &R, &M2);
    add_bubble(a, b, p0, p1, F, R, M2, bub);
  } else
    gauss_pair(c, xm - p0, p1 - p0, inv_D, r, &F, &R);
  add_panel(a, b, p0, p1, F, R, fall, rise);
}

/* rho over [lo, hi] (not containing xm inside): equal panels, at most
 * rule_width[RULES - 1] D wide */
static void rho_panels(const ehl_layer_kernel *k, double xm, double a,
                       double b, double lo, double hi, double *fall,
                       double *rise, double *bub)
{
  double len = (hi - lo) * k->inv_D, wmax = rule_width[RULES - 1];
  int P = len <= wmax ? 1 : (int)ceil(len / wmax), r = rule_for(len / P);
  for (int p = 0; p < P; p++) {
    double p0 = p ? lo + (hi - lo) * p / P : lo;
    double p1 = p + 1 < P ? lo + (hi - lo) * (p + 1) / P : hi;
    series_panel(k->t->rho, xm, a, b, p0, p1, k->inv_D, r, fall, rise, bub);
  }
}

/* [lo, hi] within NEAR D of xm: the log in closed form, rho on each side
 * of xm (its series is read at |xm - s|: even, but a kink at rounding
 * level) */
static void near_segment(const ehl_layer_kernel *k, double xm, double a,
                         double b, double lo, double hi, double *fall,
                         double *rise, double *bub)
{
  double F, R, M2;
  if (bub) {
    log_triple(xm, k->inv_D, lo, hi, &F, &R, &M2);
    add_bubble(a, b, lo, hi, F, R, M2, bub);
  } else
    log_pair(xm, k->inv_D, lo, hi, &F, &R);
  add_panel(a, b, lo, hi, F, R, fall, rise);
  if (lo < xm && xm < hi) {
    rho_panels(k, xm, a, b, lo, xm, fall, rise, bub);
    rho_panels(k, xm, a, b, xm, hi, fall, rise, bub);
  } else
    rho_panels(k, xm, a, b, lo, hi, fall, rise, bub);
}

/* [lo, hi] on one side of xm, beyond NEAR D: kappa alone, panels from the
 * near end outwards, up to half their distance from xm wide (the log's
 * singularity then lies outside the Bernstein ellipse of parameter 9.9:
 * 16 points err by 9.9^-32) */
/* The next panel [p0, p1] of a far segment walked from *s towards end,
 * away from xm: at most half its distance from xm wide (and at least the
 * widest rule's), *s moved past it; returns its rule */
static int far_panel(const ehl_layer_kernel *k, double xm, int right,
                     double end, double *s, double *p0, double *p1)
{
  const double wmax = rule_width[RULES - 1] * k->D;
  double w = fmax(wmax, 0.5 * fabs(*s - xm)), next;
  if (w >= fabs(end - *s))
    next = end;
  else
    next = right ? *s + w : *s - w;
  *p0 = right ? *s : next;
  *p1 = right ? next : *s;
  *s = next;
  return *p1 - *p0 <= wmax ? rule_for((*p1 - *p0) * k->inv_D) : RULES - 1;
}

static void far_segment(const ehl_layer_kernel *k, double xm, double a,
                        double b, double lo, double hi, double *fall,
                        double *rise, double *bub)
{
  int right = lo >= xm;
  double s = right ? lo : hi, end = right ? hi : lo;
  while (right ? s < end : s > end) {
    double p0, p1;
    int r = far_panel(k, xm, right, end, &s, &p0, &p1);
    series_panel(k->t->kappa, xm, a, b, p0, p1, k->inv_D, r, fall, rise,
                 bub);
  }
}

/* Interval [a, b]'s share of the deflection at xm: *fall to the hat of a,
 * *rise to that of b, and if bub the deflection of its bubble (s - a)(b -
 * s) into *bub, from the same panels and points; only its part within
 * XI_MAX D of xm counts */
static void interval_share(const ehl_layer_kernel *k, double xm, double a,
                           double b, double *fall, double *rise, double *bub)
{
  double W = EHL_LAYER_XI_MAX * k->D, N = NEAR * k->D;
  double lo = fmax(a, xm - W), hi = fmin(b, xm + W);
  *fall = *rise = 0.0;
  if (bub)
    *bub = 0.0;
  if (!(lo < hi))
    return;
  /* the common case, an interval narrower than 1.14 D wholly on one side
   * of xm and in one zone: one rule, no panel shares (half the time at
   * D = 100, n = 1600) */
  if (lo == a && hi == b && (b - a) * k->inv_D <= rule_width[RULES - 1] &&
      !(a < xm && xm < b)) {
    int r = rule_for((b - a) * k->inv_D), near = a >= xm - N && b <= xm + N;
    if (near || b <= xm - N || a >= xm + N) {
      double F, R, M2;
      if (bub) {
        gauss_triple(near ? k->t->rho : k->t->kappa, xm - a, b - a,
                     k->inv_D, r, fall, rise, &M2);
        add_bubble(a, b, a, b, *fall, *rise, M2, bub);
      } else
        gauss_pair(near ? k->t->rho : k->t->kappa, xm - a, b - a, k->inv_D,
                   r, fall, rise);
      if (near) {
        if (bub) {
          log_triple(xm, k->inv_D, a, b, &F, &R, &M2);
          add_bubble(a, b, a, b, F, R, M2, bub);
        } else
          log_pair(xm, k->inv_D, a, b, &F, &R);
        *fall += F;
        *rise += R;
      }
      return;
    }
  }
  if (lo < xm - N)
    far_segment(k, xm, a, b, lo, fmin(hi, xm - N), fall, rise, bub);
  {
    double nlo = fmax(lo, xm - N), nhi = fmin(hi, xm + N);
    if (nlo < nhi)
      near_segment(k, xm, a, b, nlo, nhi, fall, rise, bub);
  }
  if (hi > xm + N)
    far_segment(k, xm, a, b, fmax(lo, xm + N), hi, fall, rise, bub);
}

int ehl_layer_influence(const ehl_layer_kernel *k, size_t n, double dx,
                        double *K)
{
  /* hat_0 rises on [-dx, 0] and falls on [0, dx] */
  for (size_t m = 0; m < n; m++) {
    double xm = (double)m * dx, fall, rise, unused;
    interval_share(k, xm, -dx, 0.0, &unused, &rise, NULL);
    interval_share(k, xm, 0.0, dx, &fall, &unused, NULL);
    K[m] = rise + fall;
  }
  return EHL_SUCCESS;
}

/* the first interval [x_e, x_e+1] (e < n - 1) with x_e+1 > lo, n - 1 if
 * none */
static size_t first_interval(size_t n, const double *x, double lo)
{
  size_t l = 0, h = n - 1;
  while (l < h) {
    size_t mid = l + (h - l) / 2;
    if (x[mid + 1] > lo)
      h = mid;
    else
      l = mid + 1;
  }
  return l;
}

static void fill_row(const ehl_layer_kernel *k, size_t n, const double *x,
                     size_t m, double *row)
{
  double xm = x[m], W = EHL_LAYER_XI_MAX * k->D;
  for (size_t j = 0; j < n; j++)
    row[j] = 0.0;
  for (size_t e = first_interval(n, x, xm - W); e + 1 < n && x[e] < xm + W;
       e++) {
    double fall, rise;
    interval_share(k, xm, x[e], x[e + 1], &fall, &rise, NULL);
    row[e] += fall;
    row[e + 1] += rise;
  }
}

/* rows in blocks of ROW_BLOCK, handed to the cores as they come free (the
 * rows in the edge clusters cost more than the tails'); each entry is
 * computed the same way on any thread */
enum { ROW_BLOCK = 16 };

typedef struct {
  const ehl_layer_kernel *k;
  size_t n, rows;
  const double *x;
  double *kmat;
} rows_job;

static void fill_block(size_t b, void *data)
{
  const rows_job *job = data;
  size_t end = (b + 1) * ROW_BLOCK < job->rows ? (b + 1) * ROW_BLOCK
                                               : job->rows;
  for (size_t m = b * ROW_BLOCK; m < end; m++)
    fill_row(job->k, job->n, job->x, m, job->kmat + m * job->n);
}

int ehl_layer_hat_matrix(const ehl_layer_kernel *k, size_t n, const double *x,
                         double *kmat)
{
  /* nodes symmetric about 0: K(m, j) = K(n-1-m, n-1-j), half the rows */
  rows_job job = {k, n, ehl_centro_rows(n, x), x, kmat};
  size_t blocks = (job.rows + ROW_BLOCK - 1) / ROW_BLOCK;
  ehl_parallel_map(blocks, blocks > 1 ? 0 : 1, fill_block, NULL, &job);
  ehl_centro_complete(n, job.rows, kmat);
  return EHL_SUCCESS;
}

double ehl_layer_deflection_at(const ehl_layer_kernel *k, size_t n,
                               const double *x, const double *p, double xq)
{
  long double sum = 0.0L;
  double W = EHL_LAYER_XI_MAX * k->D;
  if (n < 2)
    return 0.0;
  for (size_t e = first_interval(n, x, xq - W); e + 1 < n && x[e] < xq + W;
       e++) {
    double fall, rise;
    interval_share(k, xq, x[e], x[e + 1], &fall, &rise, NULL);
    sum += (long double)fall * p[e] + (long double)rise * p[e + 1];
  }
  return (double)sum;
}

/* ---- the piecewise-quadratic pressure -------------------------------- */

/* G2(xi) = Int_0^1 ln|xi - tau| tau^2 dtau: the hat primitives' next
 * moment, ((1 - xi^3) ln|1 - xi| + xi^3 ln|xi|) / 3 - (1/3 + xi/2 + xi^2)
 * / 3, with ln|xi - 1| = ln|xi| + log1p(-1/xi) from |xi| >= 2 (the loss
 * ~eps xi^2 of graded.c's G0 and G1), and from |xi| >= 16 the series
 * ln|xi| / 3 - sum_k xi^-k / (k (k+3)) (the first term left out below
 * 16^-15 / 270) */
static double hat_g2(double xi)
{
  double a = fabs(xi);
  if (a >= 16) {
    double r = 1 / xi, s = 0.0;
    int K = a >= 1024 ? 5 : a >= 256 ? 7 : a >= 64 ? 9 : 14;
    for (int j = K; j >= 1; j--)
      s = (s + 1.0 / ((double)j * (j + 3))) * r;
    return log(a) / 3 - s;
  }
  if (a >= 2) {
    double la = log(a), l = log1p(-1 / xi), x3 = xi * xi * xi;
    return la / 3 + (1 - x3) / 3 * l - (1.0 / 9 + xi / 6 + xi * xi / 3);
  }
  {
    double la = xi != 0 ? log(a) : 0.0, b = 1 - xi;
    double lb = b != 0 ? log(fabs(b)) : 0.0, x3 = xi * xi * xi;
    return ((1 - x3) * lb + x3 * la) / 3 - (1.0 / 3 + xi / 2 + xi * xi) / 3;
  }
}

/* The bubble (s - a)(b - s) of [a, b] under K_D: interval_share's panels,
 * each adding the bubble's polynomial in the panel's own tau, -(u + L
 * tau)(v + L tau) with u = p0 - a, v = p0 - b, against its moments M_j =
 * Int K_D tau^j ds, j = 0..2: M0 = F + R and M1 = R are the hats', M2 the
 * log's in closed form (G2) and rho's and kappa's by the panel's
 * Gauss-Legendre rule, of the same points (exact for the polynomial times
 * the series' accuracy).  With its hats a bubble costs one more sum per
 * point: the quadratic matrix (below) takes both from one pass (ehl_compute
 * at D = 0.01, nu = 0.3, Lambda = 0.01 on n = 1600 and 3200: 0.160 and
 * 0.366 s with the bubbles on their own, 0.120 and 0.280 s so; the
 * half-space's 0.087 and 0.218 s). */
double ehl_layer_bubble(const ehl_layer_kernel *k, double xm, double a,
                        double b)
{
  double fall, rise, bub;
  interval_share(k, xm, a, b, &fall, &rise, &bub);
  return bub;
}

/* The reference (layer.h): the bubble (s - a)(b - s) of [a, b] is 2
 * Int_a^b G(s, t) dt, G the tent of apex (t - a)(b - t)/H at t on the
 * nodes a, t, b (the Green's function of -d^2/ds^2 on [a, b]), so that its
 * deflection at xm is 2 H^2 Int_0^1 tau (1 - tau) [K hat_t](xm) dtau, each
 * hat exact (interval_share), tau by Gauss-Legendre of points points.  The
 * integrand is smooth but where xm is an end of [a, b], where it goes like
 * tau^2 ln tau: 8 points are off there by 6e-6 of the largest bubble, 48
 * points by 1.5e-10 (t-layer). */
double ehl_layer_bubble_reference(const ehl_layer_kernel *k, double xm,
                                  double a, double b, int points)
{
  double H = b - a, W = EHL_LAYER_XI_MAX * k->D, sum = 0.0;
  gsl_integration_glfixed_table *g;
  if (b < xm - W || a > xm + W)
    return 0.0;
  if (!(g = gsl_integration_glfixed_table_alloc((size_t)points)))
    return NAN;
  for (int i = 0; i < points; i++) {
    double tau, w, t, f1, r1, f2, r2;
    gsl_integration_glfixed_point(0.0, 1.0, (size_t)i, &tau, &w, g);
    t = a + H * tau;
    interval_share(k, xm, a, t, &f1, &r1, NULL);
    interval_share(k, xm, t, b, &f2, &r2, NULL);
    sum += w * tau * (1 - tau) * (r1 + f2);
  }
  gsl_integration_glfixed_table_free(g);
  return 2 * H * H * sum;
}

/* the nodal second difference at node i (clamped to 1..n-2) as three
 * coefficients on p[i-1], p[i], p[i+1]; *at = i - 1 */
static void second_difference(size_t n, const double *x, size_t i,
                              size_t *at, double c[3])
{
  double h0, h1, w;
  if (i < 1)
    i = 1;
  if (i > n - 2)
    i = n - 2;
  h0 = x[i] - x[i - 1];
  h1 = x[i + 1] - x[i];
  w = 2 / (h0 + h1);
  c[0] = w / h0;
  c[1] = -w * (1 / h0 + 1 / h1);
  c[2] = w / h1;
  *at = i - 1;
}

/* Row m: the hats' coefficients (as fill_row) and, from the same pass,
 * each interval's weight w_e of its ends' second differences, -1/4 of its
 * bubble's deflection: p = p_h - (p''_e / 2) (s - a)(b - s) on it, p''_e
 * their mean (the slope then jumps at the nodes by O(h^3) on uniform
 * nodes, by (H_i^2 - H_i-1^2) p''' / 12 on graded ones; a cubic term that
 * cancels the latter changed c, A and B by less than their differences
 * between grids); then the correction */
static void quadratic_row(const ehl_layer_kernel *k, size_t n,
                          const double *x, size_t m, double *row, double *w)
{
  double xm = x[m], W = EHL_LAYER_XI_MAX * k->D;
  size_t first = first_interval(n, x, xm - W), e;
  for (size_t j = 0; j < n; j++)
    row[j] = 0.0;
  for (e = first; e + 1 < n && x[e] < xm + W; e++) {
    double fall, rise, bub;
    interval_share(k, xm, x[e], x[e + 1], &fall, &rise, &bub);
    row[e] += fall;
    row[e + 1] += rise;
    w[e] = -0.25 * bub;
  }
  for (size_t i = first; i < e; i++) {
    double c[3];
    size_t at;
    for (size_t end = i; end <= i + 1; end++) {
      second_difference(n, x, end, &at, c);
      for (int j = 0; j < 3; j++)
        row[at + (size_t)j] += w[i] * c[j];
    }
  }
}

static void fill_block_quadratic(size_t b, void *data)
{
  const rows_job *job = data;
  size_t end = (b + 1) * ROW_BLOCK < job->rows ? (b + 1) * ROW_BLOCK
                                               : job->rows;
  double *w = malloc(job->n * sizeof *w);
  for (size_t m = b * ROW_BLOCK; m < end; m++) {
    double *row = job->kmat + m * job->n;
    if (w)
      quadratic_row(job->k, job->n, job->x, m, row, w);
    else
      row[0] = NAN; /* no work space: the caller refuses the matrix */
  }
  free(w);
}

int ehl_layer_quadratic_matrix(const ehl_layer_kernel *k, size_t n,
                               const double *x, double *kmat)
{
  rows_job job = {k, n, ehl_centro_rows(n, x), x, kmat};
  size_t blocks = (job.rows + ROW_BLOCK - 1) / ROW_BLOCK;
  if (n < 3)
    return ehl_layer_hat_matrix(k, n, x, kmat);
  ehl_parallel_map(blocks, blocks > 1 ? 0 : 1, fill_block_quadratic, NULL,
                   &job);
  for (size_t m = 0; m < job.rows; m++)
    if (isnan(kmat[m * n]))
      return EHL_ENOMEM; /* a block's work space */
  ehl_centro_complete(n, job.rows, kmat);
  return EHL_SUCCESS;
}

double ehl_layer_quadratic_deflection_at(const ehl_layer_kernel *k, size_t n,
                                         const double *x, const double *p,
                                         double xq)
{
  long double sum = 0.0L;
  double W = EHL_LAYER_XI_MAX * k->D;
  if (n < 3)
    return ehl_layer_deflection_at(k, n, x, p, xq);
  for (size_t e = first_interval(n, x, xq - W); e + 1 < n && x[e] < xq + W;
       e++) {
    double fall, rise, bub, w, c[3], corr = 0.0;
    size_t at;
    interval_share(k, xq, x[e], x[e + 1], &fall, &rise, &bub);
    w = -0.25 * bub; /* as the matrix's row (quadratic_row) */
    sum += (long double)fall * p[e] + (long double)rise * p[e + 1];
    for (size_t end = e; end <= e + 1; end++) {
      second_difference(n, x, end, &at, c);
      corr += w * (c[0] * p[at] + c[1] * p[at + 1] + c[2] * p[at + 2]);
    }
    sum += (long double)corr;
  }
  return (double)sum;
}
