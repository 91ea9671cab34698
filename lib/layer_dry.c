/* layer_dry.c -- the dry contact of the elastic layer (layer_dry.h).
 *
 * For a trial half-width b, with t = x/b = cos(theta), the pressure is
 *
 *   p = a_s / sqrt(1 - t^2) + sum_{n<N} a_n sqrt(1 - t^2) U_2n(t)
 *     = a_s / sin(theta)    + sum_{n<N} a_n sin((2n+1) theta),
 *
 * even in x: a square-root edge (that of any smooth contact's edge) times
 * a Chebyshev series, plus the inverse square root that the integral
 * equation of the first kind admits at a wrong b.  K_D = (2/pi) ln|x| +
 * R(x), R = -(1/pi) ln(x^2 + D^2) - (2/pi) S(|x|/D) (layer.h): the log
 * part of each basis function's deflection is closed form (the finite
 * Hilbert transform of sqrt(1 - t^2) U_(k-1) is pi T_k, integrated once;
 * outside |t| <= 1 with T_k = (w^k + w^-k)/2), the rest, analytic with
 * singularities D off the real axis, by 16-point Gauss-Legendre panels in
 * theta no wider (in x) than max(1.5 D, 0.3 distance) and than 8/(2N+1)
 * in theta (at most 1e-16 for either: the Bernstein ellipse's rho^-32).
 * The N+1 collocation equations delta + c = x^2 at the Chebyshev points
 * t_i = cos((2i+1) pi / (4N+4)) of [0, 1] and the load b (pi a_s + pi/2
 * a_0) = load give a dense (N+2)^2 system (LAPACKE's dgesv) for (a_s, a_n,
 * c); b is the root of a_s(b) (positive for too small a b): bracketed from
 * a guess blending Hertz, Winkler and the incompressible thin layer, found
 * by regula falsi (Illinois) with 16 modes, then refined by the secant with
 * the modes D/b needs. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>
#include <lapacke.h>

#include "ehl.h"
#include "layer_dry.h"

enum {
  GL_POINTS = 16, MAX_ROOT = 100, MAX_BRACKET = 40, MAX_SECANT = 10,
  COARSE_MODES = 16, MIN_MODES = 16, MAX_MODES = 128,
  MAX_MODES_N = 512 /* ehl_layer_dry_contact_n's bound: the cost is N^3 */
};

static const double PI = 3.14159265358979323846264338327950;
static const double LN2 = 0.69314718055994530941723212145818;

typedef struct {
  const ehl_layer_kernel *k;
  double D, load;
  size_t N;               /* modes */
  double gx[GL_POINTS];   /* Gauss-Legendre nodes and weights on [-1, 1] */
  double gw[GL_POINTS];
  double *A, *z, *row;    /* (N+2)^2 column major, N+2, N+1 */
  lapack_int *ipiv;
  int failed;             /* a LAPACKE error inside the root finder */
} work;

/* R = K_D - (2/pi) ln|r| */
static double smooth_part(const work *w, double r)
{
  return -(1 / PI) * log(r * r + w->D * w->D) -
         (2 / PI) * ehl_layer_S(w->k, fabs(r) / w->D);
}

/* The deflection at x of the N+1 basis functions of half-width b: out[0]
 * that of 1/sin(theta), out[1+n] that of sin((2n+1) theta). */
static void basis_deflection(const work *w, double b, double x, double *out)
{
  const size_t N = w->N;
  const double u = fabs(x) / b, lnb = log(b), D = w->D;
  const double hmax = fmin(PI / 8, 8.0 / (2.0 * (double)N + 1));
  double theta = 0.0;
  /* log parts: (2/pi) b (ln b Int f + Int ln|u - t| f(t) dt) */
  if (u <= 1) {
    double phi = acos(u);
    out[0] = -PI * LN2;
    out[1] = 0.5 * PI * (u * u - 0.5 - LN2);
    for (size_t n = 1; n < N; n++) {
      double kk = 2.0 * (double)n + 1;
      out[1 + n] = 0.5 * PI * (cos((kk + 1) * phi) / (kk + 1) -
                               cos((kk - 1) * phi) / (kk - 1));
    }
  } else {
    double wv = u + sqrt((u - 1) * (u + 1)), iw = 1 / wv;
    out[0] = PI * log(0.5 * wv);
    out[1] = 0.5 * PI * (log(wv) + 0.5 * iw * iw - LN2);
    for (size_t n = 1; n < N; n++) {
      double kk = 2.0 * (double)n + 1;
      out[1 + n] = 0.5 * PI * (pow(iw, kk + 1) / (kk + 1) -
                               pow(iw, kk - 1) / (kk - 1));
    }
  }
  out[0] = (2 / PI) * b * (PI * lnb + out[0]);
  out[1] = (2 / PI) * b * (0.5 * PI * lnb + out[1]);
  for (size_t n = 1; n < N; n++)
    out[1 + n] *= (2 / PI) * b;
  /* R parts: b Int_0^pi R(x - b cos theta) {1, sin theta sin((2n+1)
   * theta)} dtheta on panels */
  while (theta < PI) {
    double s0 = b * cos(theta), dist = fabs(x - s0);
    double wid = fmax(1.5 * D, 0.3 * dist);
    double ce = cos(theta) - wid / b;
    double end = ce <= -1 ? PI : acos(ce);
    if (end > theta + hmax)
      end = theta + hmax;
    if (end > PI || PI - end < 1e-14)
      end = PI;
    {
      double half = 0.5 * (end - theta), mid = 0.5 * (end + theta);
      for (int q = 0; q < GL_POINTS; q++) {
        double th = mid + half * w->gx[q], st = sin(th), ct = cos(th);
        double wr = b * half * w->gw[q] * smooth_part(w, x - b * ct);
        double c2 = 2 * cos(2 * th), sprev = -st, scur = st;
        out[0] += wr;
        wr *= st;
        for (size_t n = 0; n < N; n++) { /* scur = sin((2n+1) th) */
          double snext = c2 * scur - sprev;
          out[1 + n] += wr * scur;
          sprev = scur;
          scur = snext;
        }
      }
    }
    theta = end;
  }
}

/* Solve the collocation system at half-width b; w->z = (a_s, a_n, c). */
static int solve_at(work *w, double b)
{
  const size_t N = w->N, M = N + 2;
  for (size_t i = 0; i <= N; i++) {
    double t = cos((2.0 * (double)i + 1) * PI / (4.0 * (double)N + 4));
    double x = b * t;
    basis_deflection(w, b, x, w->row);
    for (size_t j = 0; j <= N; j++)
      w->A[i + j * M] = w->row[j];
    w->A[i + (N + 1) * M] = 1.0; /* c */
    w->z[i] = x * x;
  }
  for (size_t j = 0; j < M; j++)
    w->A[N + 1 + j * M] = 0.0;
  w->A[N + 1] = PI * b;               /* Int a_s / sin theta dx */
  w->A[N + 1 + 1 * M] = 0.5 * PI * b; /* Int a_0 sin theta dx */
  w->z[N + 1] = w->load;
  if (LAPACKE_dgesv(LAPACK_COL_MAJOR, (lapack_int)M, 1, w->A, (lapack_int)M,
                    w->ipiv, w->z, (lapack_int)M) != 0)
    return EHL_EEXTERNAL;
  return EHL_SUCCESS;
}

/* the share of the load on the inverse square root: positive for too small
 * a b */
static double edge_share(double b, void *data)
{
  work *w = data;
  if (solve_at(w, b) != EHL_SUCCESS) {
    w->failed = 1;
    return NAN;
  }
  return PI * b * w->z[0] / w->load;
}

/* the first guess: Hertz, the Winkler law and the incompressible thin
 * layer, the stiffest of the thin two blended with Hertz */
static double first_guess(double D, double nu, double load)
{
  double hertz = sqrt(2 * load / PI), thin;
  double s = (1 - 2 * nu) * D / ((1 - nu) * (1 - nu));
  double incompressible = pow(15 * D * D * D * load, 0.2);
  thin = fmax(cbrt(0.75 * s * load), incompressible);
  return pow(pow(hertz, -3) + pow(thin, -3), -1.0 / 3);
}

/* modes for D/b: the series resolves edge layers of width D on a contact of
 * half-width b (measured in tests/t-layer-dry: 1e-8 in b) */
static size_t modes_for(double D, double b)
{
  double n = 12 + 4.5 * sqrt(b / D);
  return n < MIN_MODES ? MIN_MODES : n > MAX_MODES ? MAX_MODES : (size_t)n;
}

void ehl_layer_dry_free(ehl_layer_dry *d)
{
  if (!d)
    return;
  free(d->x);
  free(d->p);
  free(d->a);
  memset(d, 0, sizeof *d);
}

double ehl_layer_dry_pressure(const ehl_layer_dry *d, double x)
{
  double t, th, st, c2, sprev, scur, sum = 0.0;
  if (!d || !(fabs(x) < d->b))
    return 0.0;
  t = x / d->b;
  th = acos(t);
  st = sin(th);
  c2 = 2 * cos(2 * th);
  sprev = -st;
  scur = st;
  for (size_t n = 0; n < d->n_modes; n++) {
    double snext = c2 * scur - sprev;
    sum += d->a[n] * scur;
    sprev = scur;
    scur = snext;
  }
  return sum;
}

static int work_alloc(work *w, size_t N)
{
  const size_t M = N + 2;
  gsl_integration_glfixed_table *t;
  w->N = N;
  w->A = malloc(M * M * sizeof *w->A);
  w->z = malloc(M * sizeof *w->z);
  w->row = malloc((N + 1) * sizeof *w->row);
  w->ipiv = malloc(M * sizeof *w->ipiv);
  if (!w->A || !w->z || !w->row || !w->ipiv)
    return EHL_ENOMEM;
  if (!(t = gsl_integration_glfixed_table_alloc(GL_POINTS)))
    return EHL_ENOMEM;
  for (int q = 0; q < GL_POINTS; q++)
    gsl_integration_glfixed_point(-1, 1, (size_t)q, &w->gx[q], &w->gw[q], t);
  gsl_integration_glfixed_table_free(t);
  return EHL_SUCCESS;
}

static void work_free(work *w)
{
  free(w->A);
  free(w->z);
  free(w->row);
  free(w->ipiv);
  w->A = w->z = w->row = NULL;
  w->ipiv = NULL;
}

double ehl_layer_dry_gap(const ehl_layer_kernel *k, double D,
                         const ehl_layer_dry *d, double x)
{
  work w = {0};
  double delta = 0.0;
  if (!k || !d || !(d->b > 0) || d->n_modes == 0)
    return NAN;
  w.k = k;
  w.D = D;
  if (work_alloc(&w, d->n_modes) != EHL_SUCCESS) {
    work_free(&w);
    return NAN;
  }
  basis_deflection(&w, d->b, x, w.row);
  for (size_t n = 0; n < d->n_modes; n++)
    delta += d->a[n] * w.row[1 + n];
  work_free(&w);
  return x * x - d->c - delta;
}

/* Converged: |f| below F_TOL (f's round-off is 1e-13; b f'(b) is 0.2 to 2,
 * so 1e-12 in f is 5e-12 in b) or a step below epsrel b. */
static const double F_TOL = 1e-12;

/* the Illinois variant of regula falsi on edge_share, from a bracket [lo,
 * hi] with its values: superlinear, never leaves the bracket */
static int illinois(work *w, double lo, double flo, double hi, double fhi,
                    double epsrel, double *root)
{
  int side = 0;
  double prev = lo;
  for (int j = 0; j < MAX_ROOT; j++) {
    double x = (lo * fhi - hi * flo) / (fhi - flo), f = edge_share(x, w);
    if (w->failed)
      return EHL_EEXTERNAL;
    if (fabs(f) <= F_TOL || fabs(x - prev) <= epsrel * x) {
      *root = x;
      return EHL_SUCCESS;
    }
    prev = x;
    if ((f > 0) == (flo > 0)) {
      lo = x;
      flo = f;
      if (side == -1)
        fhi *= 0.5;
      side = -1;
    } else {
      hi = x;
      fhi = f;
      if (side == 1)
        flo *= 0.5;
      side = 1;
    }
  }
  return EHL_ENOCONV;
}

/* the secant on edge_share from b and b (1 + 1e-6), to F_TOL or 1e-11 in
 * b; EHL_ENOCONV if it leaves [b/2, 2b] or takes more than MAX_SECANT
 * solves */
static int secant(work *w, double b, double *root)
{
  double b0 = b, b1 = b * (1 + 1e-6), f0 = edge_share(b0, w), f1;
  if (w->failed)
    return EHL_EEXTERNAL;
  for (int j = 0; j < MAX_SECANT; j++) {
    double b2;
    f1 = edge_share(b1, w);
    if (w->failed)
      return EHL_EEXTERNAL;
    if (fabs(f1) <= F_TOL) {
      *root = b1;
      return EHL_SUCCESS;
    }
    if (f1 == f0)
      return EHL_ENOCONV;
    b2 = b1 - f1 * (b1 - b0) / (f1 - f0);
    if (!(b2 > 0.5 * b && b2 < 2 * b))
      return EHL_ENOCONV;
    b0 = b1;
    f0 = f1;
    b1 = b2;
    if (fabs(b1 - b0) <= 1e-11 * b1) {
      *root = b1;
      return EHL_SUCCESS;
    }
  }
  return EHL_ENOCONV;
}

/* bracket the root of edge_share from the guess b0, widening by 1.1^j:
 * [*lo, *hi] with its values (*lo = *hi if f(b0) = 0) */
static int bracket(work *w, double b0, double *lo, double *flo, double *hi,
                   double *fhi)
{
  double f0 = edge_share(b0, w), step = 1.05;
  if (w->failed)
    return EHL_EEXTERNAL;
  if (f0 == 0) {
    *lo = *hi = b0;
    *flo = *fhi = 0;
    return EHL_SUCCESS;
  }
  for (int j = 0; j < MAX_BRACKET; j++) {
    double b1 = f0 > 0 ? b0 * step : b0 / step, f1 = edge_share(b1, w);
    if (w->failed)
      return EHL_EEXTERNAL;
    if ((f1 > 0) != (f0 > 0) || f1 == 0) {
      *lo = fmin(b0, b1);
      *hi = fmax(b0, b1);
      *flo = b0 < b1 ? f0 : f1;
      *fhi = b0 < b1 ? f1 : f0;
      return EHL_SUCCESS;
    }
    b0 = b1;
    f0 = f1;
    step *= 1.1;
  }
  return EHL_ENOCONV;
}

/* the root of edge_share from the guess b0: bracket, then Illinois */
static int find_root(work *w, double b0, double epsrel, double *root)
{
  double lo, flo, hi, fhi;
  int rc = bracket(w, b0, &lo, &flo, &hi, &fhi);
  if (rc != EHL_SUCCESS)
    return rc;
  if (lo == hi || flo == 0 || fhi == 0) {
    *root = flo == 0 ? lo : hi;
    return EHL_SUCCESS;
  }
  return illinois(w, lo, flo, hi, fhi, epsrel, root);
}

int ehl_layer_dry_contact_n(const ehl_layer_kernel *k, double D, double nu,
                            double load, size_t n_modes, ehl_layer_dry *out)
{
  work w = {0};
  ehl_layer_dry d = {0};
  double b, b0, pmax = 0.0;
  int rc;
  if (!k || !out || !(D > 0) || !isfinite(D) || !(nu >= 0 && nu <= 0.5) ||
      !(load > 0) || !isfinite(load) || n_modes > MAX_MODES_N)
    return EHL_EINVAL;
  w.k = k;
  w.D = D;
  w.load = load;
  { /* is k made with this D?  K_D at x = D from k (xi = D / k's D)
     * against the split here (xi = 1) */
    double kd = ehl_layer_kernel_at(k, D), mine = smooth_part(&w, D) +
                                                  (2 / PI) * log(D);
    if (!(fabs(kd - mine) <= 1e-12 * (1 + fabs(kd))))
      return EHL_EINVAL;
  }
  b0 = first_guess(D, nu, load);
  /* a coarse pass (COARSE_MODES: 1e-5 in b at D/b = 0.01, 1e-13 for D/b
   * > 0.1) brackets the root and finds it to 1e-11; the modes for its D/b,
   * if more, take the secant from there (4 or 5 solves) */
  if ((rc = work_alloc(&w, COARSE_MODES)) != EHL_SUCCESS)
    goto fail;
  if ((rc = find_root(&w, b0, 1e-11, &b)) != EHL_SUCCESS)
    goto fail;
  if (n_modes == 0)
    n_modes = modes_for(D, b);
  if (n_modes != COARSE_MODES) {
    work_free(&w);
    if ((rc = work_alloc(&w, n_modes)) != EHL_SUCCESS)
      goto fail;
    if ((rc = secant(&w, b, &b)) != EHL_SUCCESS &&
        (rc = find_root(&w, b, 1e-11, &b)) != EHL_SUCCESS)
      goto fail;
  }
  if ((rc = solve_at(&w, b)) != EHL_SUCCESS)
    goto fail;
  /* the remainder of the inverse square root (its share below 1e-12)
   * goes to a_0, which carries the same load: Int p = load exactly */
  w.z[1] += 2 * w.z[0];
  d.b = b;
  d.c = w.z[n_modes + 1];
  d.n_modes = n_modes;
  d.m = 4 * n_modes + 1;
  d.a = malloc(n_modes * sizeof *d.a);
  d.x = malloc(d.m * sizeof *d.x);
  d.p = malloc(d.m * sizeof *d.p);
  rc = EHL_ENOMEM;
  if (!d.a || !d.x || !d.p)
    goto fail;
  memcpy(d.a, w.z + 1, n_modes * sizeof *d.a);
  for (size_t i = 0; i < d.m; i++) {
    d.x[i] = -b * cos(PI * (double)i / (double)(d.m - 1));
    d.p[i] = i == 0 || i + 1 == d.m ? 0.0 : ehl_layer_dry_pressure(&d, d.x[i]);
    pmax = fmax(pmax, d.p[i]);
  }
  d.x[0] = -b;
  d.x[d.m - 1] = b;
  /* admissible: p >= 0 inside (to round-off), h > 0 outside */
  rc = EHL_ENOCONV;
  for (size_t i = 1; i + 1 < d.m; i++)
    if (d.p[i] < -1e-10 * pmax)
      goto fail;
  work_free(&w);
  for (int j = 0; j < 6; j++) { /* x = 2 b down to (1 + 1e-3) b */
    double x = b * (1 + pow(4.0, -j)), h = ehl_layer_dry_gap(k, D, &d, x);
    if (!(h > 0)) {
      rc = isnan(h) ? EHL_ENOMEM : EHL_ENOCONV;
      goto fail;
    }
  }
  *out = d;
  return EHL_SUCCESS;
fail:
  work_free(&w);
  ehl_layer_dry_free(&d);
  return rc;
}

int ehl_layer_dry_contact(const ehl_layer_kernel *k, double D, double nu,
                          double load, ehl_layer_dry *out)
{
  return ehl_layer_dry_contact_n(k, D, nu, load, 0, out);
}
