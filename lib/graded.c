/* graded.c -- EHL_GRID_GRADED: nodes placed by a smooth map, free of any
 * FFT grid, and the exact influence coefficients of piecewise-linear hats on
 * arbitrary nodes.
 *
 * Nodes.  The node density is
 *
 *     rho(x) = 1 / sqrt(L^2 + x^2)
 *            + alpha [1 / sqrt(d^2 + (x - 1)^2) + 1 / sqrt(d^2 + (x + 1)^2)],
 *
 * a tail grading (spacing ~ |x| far away, so a domain of thousands of
 * contact widths costs a few dozen nodes) plus two edge clusters of width
 * d = delta / 4 at the dry contact edges, delta the boundary-layer scale
 * (Lambda^(2/5) thick, Lambda^(1/2) thin; doc/model.md sec. 4).  Its
 * integral is F(x) = asinh(x / L) + alpha [asinh((x-1)/d) + asinh((x+1)/d)],
 * and node i of N intervals solves F(x_i) = F(x_min) + (i/N) (F(x_max) -
 * F(x_min)).  The map depends on Lambda and the domain alone, never on N,
 * and i/N = 2i/(2N) exactly in floating point, so the grid of N/2 intervals
 * is every other node of the grid of N, bit for bit: refinement is nested
 * and Richardson extrapolation is legitimate.  A fixed share of the nodes
 * falls inside each layer |x -+ 1| < d whatever Lambda is (the layer holds
 * 2 alpha asinh(1) of F, and F's range grows only like ln(1/d)), so the
 * error at fixed N is flat in Lambda.  Above Lambda = 1/2 the contact is no
 * longer Hertzian (no edge layers): alpha = 0 and L is the horizontal length
 * max(1, sqrt|c|) / 2.  A substrate may add there a core of weight g (its
 * model's rigid_core), F += g atan(x / Lh) with Lh = 2 L: a density g / Lh
 * at the centre, 1 / (1 + (x / Lh)^2) of it beyond, where the tails'
 * 1 / sqrt(L^2 + x^2) puts too few nodes for a length of its own far below
 * Lh (the incompressible thin layer's D: model_layer.c).
 *
 * Influence coefficients.  K(m, j) = (2/pi) Int ln|x_m - s| hat_j(s) ds
 * (eq. E).  On an interval [x_e, x_e + H], with s = x_e + tau H and
 * xi = (x_m - x_e) / H, the two linear pieces give
 *
 *     Int ln|x_m - s| tau ds       = H (ln H / 2 + G1(xi))
 *     Int ln|x_m - s| (1 - tau) ds = H (ln H / 2 + G0(xi) - G1(xi))
 *
 * with G0 = Int_0^1 ln|xi - tau| dtau and G1 = Int_0^1 ln|xi - tau| tau dtau:
 *
 *     G0 = xi ln|xi| - (xi - 1) ln|xi - 1| - 1,
 *     G1 = (xi^2 ln|xi| - (xi^2 - 1) ln|xi - 1|) / 2 - (2 xi + 1) / 4.
 *
 * These lose ~eps xi^2 to cancellation as written; for |xi| >= 2 the form
 * ln|xi - 1| = ln|xi| + log1p(-1/xi) cuts that to ~eps |xi|, and for
 * |xi| >= SERIES_FROM the series of ln(1 - tau/xi),
 *
 *     G0 = ln|xi| - sum_k xi^-k / (k (k+1)),
 *     G0 - G1 = ln|xi| / 2 - sum_k xi^-k / (k (k+1) (k+2)),
 *
 * is exact to rounding with SERIES_TERMS terms (the first one left out is
 * below 16^-15 / 240 = 4e-21).  On uniform nodes these coefficients are
 * influence.c's, which t-graded checks, with quadrature on graded nodes. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "solver_impl.h"

enum { SERIES_FROM = 16, SERIES_TERMS = 14 };

static const double TWO_OVER_PI = 0.63661977236758134307553505349006;

/* 1 / (k (k+1)) and 1 / (k (k+1) (k+2)), k = 1..SERIES_TERMS */
static double series_c0[SERIES_TERMS + 1], series_c1[SERIES_TERMS + 1];

static void series_init(void)
{
  for (int k = 1; k <= SERIES_TERMS; k++) {
    series_c0[k] = 1.0 / ((double)k * (k + 1));
    series_c1[k] = 1.0 / ((double)k * (k + 1) * (k + 2));
  }
}

/* G0 and G0 - G1 by the series, given ln|xi| and r = 1/xi: as many terms
 * as |xi| needs for the first one left out to fall below 1e-17 (|xi| >=
 * 2^10: 5, 2^8: 7, 2^6: 9, else SERIES_TERMS), which also bounds the error
 * relative to ln|xi| */
static inline void hat_series(double r, double la, double *g0, double *g01)
{
  double a = fabs(r), s0 = 0.0, s1 = 0.0;
  int K = a <= 0x1p-10 ? 5 : a <= 0x1p-8 ? 7 : a <= 0x1p-6 ? 9 : SERIES_TERMS;
  for (int k = K; k >= 1; k--) {
    s0 = (s0 + series_c0[k]) * r;
    s1 = (s1 + series_c1[k]) * r;
  }
  *g0 = la - s0;
  *g01 = 0.5 * la - s1;
}

/* G0 and G0 - G1 in closed form, |xi| < SERIES_FROM */
static inline void hat_closed(double xi, double *g0, double *g01)
{
  double a = fabs(xi), G0, G1;
  if (a >= 2) {
    double la = log(a), l = log1p(-1.0 / xi);
    G0 = la - (xi - 1) * l - 1;
    G1 = 0.5 * (la - (xi * xi - 1) * l) - (2 * xi + 1) / 4;
  } else {
    double la = xi != 0 ? log(a) : 0.0, b = xi - 1;
    double lb = b != 0 ? log(fabs(b)) : 0.0;
    G0 = xi * la - b * lb - 1;
    G1 = 0.5 * (xi * xi * la - (xi * xi - 1) * lb) - (2 * xi + 1) / 4;
  }
  *g0 = G0;
  *g01 = G0 - G1;
}

void ehl_hat_integrals(double xi, double *g0, double *g01)
{
  if (!series_c0[1])
    series_init();
  if (fabs(xi) >= SERIES_FROM)
    hat_series(1.0 / xi, log(fabs(xi)), g0, g01);
  else
    hat_closed(xi, g0, g01);
}

/* Rows [lo, hi) of K: row by row (contiguous writes); interval e adds to
 * hats e and e + 1.  a and b are this thread's two rows of work. */
typedef struct {
  size_t n, lo, hi;
  const double *x, *H, *lnH;
  double *kmat, *a, *b;
} kernel_rows;

/* The far intervals' two hat integrals, a_e = w (ln H/2 + G0 - G1) on hat
 * e and b_e = w (ln H/2 + G1) on hat e + 1 (w = 2 H/pi), for every e of the
 * row, with a[e] = ln|x_m - x_e| on entry.  All SERIES_TERMS terms for
 * every e: a loop without branches, which the compiler vectorizes (4
 * entries at a time with AVX2, the clone chosen at load time); the near
 * intervals, where the series does not hold, are overwritten after.  The
 * logs stay outside (libm's, to the last bit: the deflection near dry is
 * 1e8 times the film).  n = 3201: 23 -> 8 ns per entry on one core. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    defined(__has_attribute)
#if __has_attribute(target_clones)
__attribute__((target_clones("avx2", "default")))
#endif
#endif
static void row_series(size_t ne, double xm, const double *restrict x,
                       const double *restrict H, const double *restrict lnH,
                       double *restrict a, double *restrict b)
{
#pragma omp simd
  for (size_t e = 0; e < ne; e++) {
    double h = H[e], r = h / (xm - x[e]), w = TWO_OVER_PI * h;
    double la = a[e] - lnH[e], half_ln = 0.5 * lnH[e], s0 = 0.0, s1 = 0.0;
#pragma GCC unroll 14
    for (int k = SERIES_TERMS; k >= 1; k--) {
      s0 = (s0 + series_c0[k]) * r;
      s1 = (s1 + series_c1[k]) * r;
    }
    /* g0 = la - s0, g01 = la/2 - s1 (hat_series) */
    a[e] = w * (half_ln + (0.5 * la - s1));
    b[e] = w * (half_ln + (la - s0) - (0.5 * la - s1));
  }
}

static void fill_rows(size_t t, void *arg)
{
  const kernel_rows *k = (const kernel_rows *)arg + t;
  const size_t n = k->n;
  double *a = k->a, *b = k->b;
  for (size_t m = k->lo; m < k->hi; m++) {
    double *row = k->kmat + m * n, xm = k->x[m], rise = 0.0;
    for (size_t e = 0; e + 1 < n; e++)
      a[e] = log(fabs(xm - k->x[e]));
    row_series(n - 1, xm, k->x, k->H, k->lnH, a, b);
    for (size_t e = 0; e + 1 < n; e++) {
      double h = k->H[e], dx = xm - k->x[e], g0, g01;
      if (fabs(dx) < SERIES_FROM * h) {
        double w = TWO_OVER_PI * h, half_ln = 0.5 * k->lnH[e];
        hat_closed(dx / h, &g0, &g01);
        a[e] = w * (half_ln + g01);      /* hat e falls on e      */
        b[e] = w * (half_ln + g0 - g01); /* hat e + 1 rises on e  */
      }
    }
    for (size_t e = 0; e + 1 < n; e++) {
      row[e] = rise + a[e];
      rise = b[e];
    }
    row[n - 1] = rise;
  }
}

/* Rows per thread below which one thread does it all (thread start-up
 * against 1e5 entries). */
#define ROWS_PER_THREAD 256
#define MAX_THREADS 8

size_t ehl_centro_rows(size_t n, const double *x)
{
  if (n < 2)
    return n;
  for (size_t i = 0; i < n; i++)
    if (x[i] != -x[n - 1 - i])
      return n;
  return n / 2 + 1;
}

void ehl_centro_complete(size_t n, size_t rows, double *kmat)
{
  for (size_t m = rows; m < n; m++) {
    const double *src = kmat + (n - 1 - m) * n;
    double *row = kmat + m * n;
    for (size_t j = 0; j < n; j++)
      row[j] = src[n - 1 - j];
  }
}

int ehl_hat_kernel_matrix(size_t n, const double *x, double *kmat)
{
  /* nodes symmetric about 0 (graded.c makes them so on a symmetric
   * domain): K(m, j) = K(n-1-m, n-1-j), so half the rows suffice */
  int threads = 1;
  size_t rows = ehl_centro_rows(n, x);
  double *H = malloc((2 + 2 * MAX_THREADS) * n * sizeof(double)),
         *lnH = H + n;
  kernel_rows part[MAX_THREADS];
  if (!H)
    return EHL_ENOMEM;
  if (!series_c0[1])
    series_init();
  for (size_t e = 0; e + 1 < n; e++) {
    H[e] = x[e + 1] - x[e];
    lnH[e] = log(H[e]);
  }
  /* the entries are independent: split the rows over the cores (each
   * entry is computed the same way on any thread, so K does not depend on
   * the split); n = 6401: 1.2 s on one core */
  {
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    while (threads < MAX_THREADS && threads < cores &&
           rows / (size_t)(threads + 1) >= ROWS_PER_THREAD)
      threads++;
  }
  for (int t = 0; t < threads; t++)
    part[t] = (kernel_rows){n, rows * (size_t)t / (size_t)threads,
                            rows * (size_t)(t + 1) / (size_t)threads, x, H,
                            lnH, kmat, H + (2 + 2 * (size_t)t) * n,
                            H + (3 + 2 * (size_t)t) * n};
  ehl_parallel_map((size_t)threads, threads, fill_rows, NULL, part);
  ehl_centro_complete(n, rows, kmat);
  free(H);
  return EHL_SUCCESS;
}

double ehl_hat_deflection_at(size_t n, const double *x, const double *p,
                             double xq)
{
  /* summed in long double: the O(1) terms of a deflection whose film,
   * x^2 - c - delta, is 1e-8 of it near dry (h0 at Lambda = 1e-12 moved
   * by 2e-6 of itself between n = 6400 and 8192 with a double sum) */
  long double sum = 0.0L;
  if (!series_c0[1])
    series_init();
  for (size_t e = 0; e + 1 < n; e++) {
    double h = x[e + 1] - x[e], ln_h = log(h), dx = xq - x[e], g0, g01;
    if (fabs(dx) >= SERIES_FROM * h)
      hat_series(h / dx, log(fabs(dx)) - ln_h, &g0, &g01);
    else
      hat_closed(dx / h, &g0, &g01);
    sum += h * ((0.5 * ln_h + g01) * p[e] + (0.5 * ln_h + g0 - g01) * p[e + 1]);
  }
  return (double)(TWO_OVER_PI * sum);
}

/* ---- nodes ---------------------------------------------------------- */

typedef struct {
  double L, d, alpha, b, target;
  double core, core_width; /* the core g atan(x / core_width); g = 0: none */
  double bend, bend_at, bend_width; /* the pin's bend (pin_map); 0: none */
  double bend2, bend2_at;           /* the second pin's, of the same width */
} map_params;

/* A bend s exp(-z^2) of the map at F0, z = (F0 - at) / W.  Beyond 9
 * widths it is below exp(-81) |s|, and where that is below 2^-54 |F0|, less
 * than half of F's last bit, F + bend rounds to F: 0 is returned without
 * exp (bit for bit the sum; most of a grid's nodes lie there). */
#define BEND_SKIP_Z2 81.0

static double bend_term(double s, double at, double W, double F0)
{
  double z = (F0 - at) / W;
  if (s == 0 || (z * z >= BEND_SKIP_Z2 &&
                 fabs(s) * exp(-BEND_SKIP_Z2) < 0x1p-54 * fabs(F0)))
    return 0.0;
  return s * exp(-z * z);
}

static double map_F(double x, void *data)
{
  const map_params *m = data;
  double F = asinh(x / m->L), F0;
  if (m->alpha > 0)
    F += m->alpha * (asinh((x - m->b) / m->d) + asinh((x + m->b) / m->d));
  if (m->core > 0)
    F += m->core * atan(x / m->core_width);
  F0 = F; /* both bends take the unbent F (pin_map2) */
  F += bend_term(m->bend, m->bend_at, m->bend_width, F0);
  F += bend_term(m->bend2, m->bend2_at, m->bend_width, F0);
  return F - m->target;
}

/* The pin (ehl_grid_spec): F + s exp(-((F - F(pin)) / W)^2), a bend of
 * the map in its own variable, with W = PIN_WIDTH steps of the grid of
 * pin_N intervals and s (at most half a step) such that pin is node j of
 * that grid, j the nearest.  |s| / W <= 1 / (2 PIN_WIDTH), so the bent
 * map stays monotone (its slope is F' (1 + s dB/dF), |dB/dF| <= 0.86 / W)
 * and, a fixed smooth map, keeps every level nested and the refinement
 * regular; the pinned node is pin to rounding on every grid of N a multiple
 * of pin_N.  The ends keep their places (the targets are taken from the
 * bent map there). */
#define PIN_WIDTH 16.0

static void pin_map2(const ehl_grid_spec *g, map_params *mp);

static void pin_map(const ehl_grid_spec *g, map_params *mp)
{
  double a, b, Fp, t, Ba, Bb, za, zb;
  long j;
  mp->bend = 0.0;
  mp->bend2 = 0.0;
  if (g->pin2_set) {
    pin_map2(g, mp);
    return;
  }
  if (g->pin_N == 0 || !(g->pin > g->x_min && g->pin < g->x_max))
    return;
  mp->target = 0.0;
  a = map_F(g->x_min, mp);
  b = map_F(g->x_max, mp);
  Fp = map_F(g->pin, mp);
  j = lround((Fp - a) / (b - a) * (double)g->pin_N);
  if (j <= 0 || j >= (long)g->pin_N)
    return;
  t = (double)j / (double)g->pin_N;
  mp->bend_at = Fp;
  mp->bend_width = PIN_WIDTH * (b - a) / (double)g->pin_N;
  za = (a - Fp) / mp->bend_width;
  zb = (b - Fp) / mp->bend_width;
  Ba = exp(-za * za);
  Bb = exp(-zb * zb);
  /* Fp + s - (a + s Ba) = t (b + s Bb - a - s Ba) */
  mp->bend = (t * (b - a) - (Fp - a)) / (1 - Ba - t * (Bb - Ba));
}

/* Two pins (ehl_grid_spec's pin2: a cavity's rupture and reformation):
 * F + s1 B1 + s2 B2, each B_k = exp(-((F - F(pin_k)) / W)^2) of the one
 * width W, with s1 and s2 from the 2 x 2 linear system that makes pin_k
 * node j_k of the grid of pin_N intervals (j_k the nearest) with the ends
 * kept.  Far apart (pin2 a few W beyond pin) the system is diagonal and
 * each s_k at most half a step, as for one pin.  Near (a short cavity,
 * thick Lambda = 1e-3, P = 0.1: 1.3 steps of the coarsest level), s1 and s2
 * grow large and opposite, and s1 B1 + s2 B2 is then a shift plus a local
 * stretch of the map by (j2 - j1) steps / (F2 - F1), still smooth on the
 * scale W: j2 is at least j1 + 1, and the map is bent only if it stays
 * monotone with margin, its slope factor 1 + s1 B1' + s2 B2' >= 1/2 at
 * every point of the bends (sampled at W / 64).  Else it is not bent at
 * all (the caller checks that its pins are nodes: ehl_solver_has_node). */
static void pin_map2(const ehl_grid_spec *g, map_params *mp)
{
  double a, b, Fk[2], t[2], M[2][2], rhs[2], det, W, s1, s2;
  long j[2];
  double pins[2] = {g->pin, g->pin2};
  if (g->pin_N == 0 || !(g->pin > g->x_min && g->pin2 > g->pin &&
                         g->pin2 < g->x_max))
    return;
  mp->target = 0.0;
  a = map_F(g->x_min, mp);
  b = map_F(g->x_max, mp);
  W = PIN_WIDTH * (b - a) / (double)g->pin_N;
  for (int k = 0; k < 2; k++) {
    Fk[k] = map_F(pins[k], mp);
    j[k] = lround((Fk[k] - a) / (b - a) * (double)g->pin_N);
    t[k] = (double)j[k] / (double)g->pin_N;
  }
  if (j[1] <= j[0])
    j[1] = j[0] + 1;
  t[1] = (double)j[1] / (double)g->pin_N;
  if (j[0] <= 0 || j[1] >= (long)g->pin_N)
    return;
  /* row m: F_m + sum_k s_k B_k(x_m) - a - sum_k s_k B_k(a)
   *        = t_m (b - a + sum_k s_k (B_k(b) - B_k(a))) */
  for (int m = 0; m < 2; m++) {
    for (int k = 0; k < 2; k++) {
      double zm = (Fk[m] - Fk[k]) / W, za = (a - Fk[k]) / W,
             zb = (b - Fk[k]) / W, Ba = exp(-za * za), Bb = exp(-zb * zb);
      M[m][k] = exp(-zm * zm) - Ba - t[m] * (Bb - Ba);
    }
    rhs[m] = t[m] * (b - a) - (Fk[m] - a);
  }
  det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
  s1 = (rhs[0] * M[1][1] - M[0][1] * rhs[1]) / det;
  s2 = (M[0][0] * rhs[1] - M[1][0] * rhs[0]) / det;
  if (!isfinite(s1) || !isfinite(s2))
    return;
  for (double F = Fk[0] - 6 * W; F <= Fk[1] + 6 * W; F += W / 64) {
    double z1 = (F - Fk[0]) / W, z2 = (F - Fk[1]) / W;
    double slope =
        1 - 2 * (s1 * z1 * exp(-z1 * z1) + s2 * z2 * exp(-z2 * z2)) / W;
    if (!(slope >= 0.5))
      return;
  }
  mp->bend_width = W;
  mp->bend_at = Fk[0];
  mp->bend2_at = Fk[1];
  mp->bend = s1;
  mp->bend2 = s2;
}

void ehl_graded_params(const ehl_grid_spec *g, double *L, double *d,
                       double *alpha, double *b)
{
  /* the clusters sit at the dry contact's edges +-b (1 but for a layer,
   * whose contact is narrower), the tails graded from its scale */
  double delta = g->model->edge_width(g->model, g->Lambda);
  *b = g->model->contact_halfwidth;
  if (g->Lambda < 0.5) {
    *L = *b;
    *d = 0.25 * fmin(delta, *b);
    *alpha = 1.0;
  } else {
    *L = 0.5 * g->Lh;
    *d = 1.0;
    *alpha = 0.0;
  }
}

/* The map of g without its pins: ehl_graded_params, and the model's core
 * where the map has no edge clusters */
static void map_of(const ehl_grid_spec *g, map_params *mp)
{
  ehl_graded_params(g, &mp->L, &mp->d, &mp->alpha, &mp->b);
  mp->core = mp->alpha == 0 ? g->model->rigid_core : 0.0;
  mp->core_width = 2 * mp->L;
}

double ehl_graded_range(const ehl_grid_spec *g)
{
  map_params mp = {0};
  map_of(g, &mp);
  mp.target = 0.0;
  return map_F(g->x_max, &mp) - map_F(g->x_min, &mp);
}

/* x in [lo, hi] with F(x) = target, to rounding (GSL's Brent) */
static double map_inverse(gsl_root_fsolver *solver, map_params *mp,
                          double target, double lo, double hi)
{
  gsl_function f = {map_F, mp};
  int status = GSL_CONTINUE;
  mp->target = target;
  gsl_root_fsolver_set(solver, &f, lo, hi);
  for (int it = 0; it < 200 && status == GSL_CONTINUE; it++) {
    if (gsl_root_fsolver_iterate(solver) != GSL_SUCCESS)
      break;
    lo = gsl_root_fsolver_x_lower(solver);
    hi = gsl_root_fsolver_x_upper(solver);
    status = gsl_root_test_interval(lo, hi, 1e-300, 2 * DBL_EPSILON);
  }
  return gsl_root_fsolver_root(solver);
}

/* The nodes of a map, kept across its grids.  Node k of N intervals
 * inside the domain solves F(x) = F0 + (k/N) (F1 - F0) from the one
 * bracket [x_min, x_max], and k/N = (k m)/(N m) exactly: on every grid of
 * the map, whatever its N or its extension, the node at a fraction t of
 * the domain is the same double.  So is the node j steps / r beyond an
 * end in an extension of e steps of the grid of N: (2j step)/(2r) is
 * (j step)/r, for refinements r that differ by powers of 2.  A family
 * solves one map on N, 2N, 4N, 8N and its truncation pair on N extended
 * r and 2r times finer (and a cavitating one two more maps, the pin's,
 * which are not symmetric, so that each node is solved for), and Brent's
 * dozen evaluations of F per node took a quarter of the thin coating's
 * cavitating run (Lambda = 1, n = 6400).  Within a scope
 * (ehl_nodes_scope_begin .. end: one ehl_family_compute) the calling
 * thread keeps the nodes of the finest grid of its last NODE_SLOTS maps
 * and extensions; a grid takes those at its places and solves the
 * others, the values bit for bit those it would have solved.  The ends
 * (of the domain, of an extension) are not taken: a grid without
 * extension has the domain's exactly, an extended one solves them.  Each
 * call starts cold. */
typedef struct {
  map_params mp;       /* the map (its target unused)                 */
  double x_min, x_max; /* the domain, the bracket of its nodes          */
  int symmetric;       /* the right half the mirror of the left         */
  int side;            /* 0 the domain, -1 / +1 the left / right extension */
  size_t base_N, ext;  /* an extension's: the grid's N and its steps    */
  size_t res;          /* resolution kept: N (domain) or r (extension)  */
  double *x;           /* its nodes 0..res (domain), 0..res ext (extension)
                          from the end out; NULL: an empty slot         */
  unsigned long used;  /* when last used (the oldest makes room)        */
} node_slot;

enum { NODE_SLOTS = 8 };
static _Thread_local node_slot node_cache[NODE_SLOTS];
static _Thread_local unsigned long node_clock;
static _Thread_local int node_scope;

void ehl_nodes_scope_begin(void)
{
  node_scope++;
}

void ehl_nodes_scope_end(void)
{
  if (node_scope > 0 && --node_scope == 0)
    for (int i = 0; i < NODE_SLOTS; i++) {
      free(node_cache[i].x);
      node_cache[i] = (node_slot){0};
    }
}

static int same_nodes(const node_slot *c, const node_slot *key)
{
  const map_params *a = &c->mp, *b = &key->mp;
  return c->x && a->L == b->L && a->d == b->d && a->alpha == b->alpha &&
         a->b == b->b && a->core == b->core &&
         a->core_width == b->core_width && a->bend == b->bend &&
         a->bend_at == b->bend_at && a->bend_width == b->bend_width && a->bend2 == b->bend2 &&
         a->bend2_at == b->bend2_at && c->x_min == key->x_min &&
         c->x_max == key->x_max && c->symmetric == key->symmetric &&
         c->side == key->side && c->base_N == key->base_N &&
         c->ext == key->ext;
}

/* The resolutions a and b share their places (m = b / a or a / b): any
 * two of the domain's, powers of 2 apart for an extension's */
static int nested(const node_slot *key, size_t a, size_t b, size_t m)
{
  return (a >= b ? a % b : b % a) == 0 && (key->side == 0 || !(m & (m - 1)));
}

/* The kept nodes at key's places 0 < k < count (key->res the resolution),
 * into x[k] (x of count + 1 values, NAN where none is kept). */
static void nodes_lookup(const node_slot *key, size_t count, double *x)
{
  for (size_t k = 0; k <= count; k++)
    x[k] = NAN;
  for (int i = 0; i < NODE_SLOTS; i++) {
    node_slot *c = &node_cache[i];
    size_t kept = key->side ? c->res * c->ext : c->res;
    if (!same_nodes(c, key))
      continue;
    if (c->res >= key->res && nested(key, c->res, key->res,
                                     c->res / key->res)) {
      size_t m = c->res / key->res; /* a finer grid: every node */
      for (size_t k = 1; k < count; k++)
        x[k] = c->x[k * m];
    } else if (nested(key, c->res, key->res, key->res / c->res)) {
      size_t m = key->res / c->res; /* a coarser one: every m-th */
      for (size_t k = 1; k < kept; k++)
        x[k * m] = c->x[k];
    }
    c->used = ++node_clock;
    return;
  }
}

/* Keep x[0..count], key's nodes at its resolution, if they are the finest
 * yet of key's map and place (or none is kept); a failed allocation keeps
 * nothing. */
static void nodes_keep(const node_slot *key, size_t count, const double *x)
{
  node_slot *c = NULL;
  double *copy;
  for (int i = 0; i < NODE_SLOTS && !c; i++)
    if (same_nodes(&node_cache[i], key))
      c = &node_cache[i];
  if (c && c->res >= key->res)
    return;
  if (!c) {
    c = &node_cache[0];
    for (int i = 1; i < NODE_SLOTS; i++)
      if (node_cache[i].used < c->used)
        c = &node_cache[i];
  }
  if ((copy = malloc((count + 1) * sizeof *copy)) != NULL) {
    memcpy(copy, x, (count + 1) * sizeof *copy);
    free(c->x);
    *c = *key;
    c->x = copy;
    c->used = ++node_clock;
  }
}

int ehl_graded_extend(const ehl_grid_spec *g, double factor, int refine,
                      ehl_grid_spec *out)
{
  map_params mp = {0};
  double step, ends[2] = {g->x_min, g->x_max};
  size_t add[2] = {0, 0};
  map_of(g, &mp);
  pin_map(g, &mp);
  mp.target = 0.0;
  step = (map_F(g->x_max, &mp) - map_F(g->x_min, &mp)) / (double)g->N;
  /* each end moves out by whole steps of F, at least to factor times its
   * distance from the contact's centre (the map is odd: symmetric domains
   * stay symmetric) */
  for (int k = 0; k < 2; k++) {
    double dF = fabs(map_F(factor * ends[k], &mp) - map_F(ends[k], &mp));
    add[k] = (size_t)ceil(dF / step - 1e-9);
  }
  if (g->x_min == -g->x_max)
    add[0] = add[1] = add[0] > add[1] ? add[0] : add[1];
  *out = *g;
  out->ext_left = add[0];
  out->ext_right = add[1];
  out->ext_refine = refine > 1 ? refine : 1;
  return EHL_SUCCESS;
}

size_t ehl_graded_intervals(const ehl_grid_spec *g)
{
  size_t r = g->ext_refine > 1 ? (size_t)g->ext_refine : 1;
  return g->N + r * (g->ext_left + g->ext_right);
}

int ehl_grid_graded(const ehl_grid_spec *g, double *x)
{
  map_params mp = {0};
  double F0, F1, step, lo, hi, *kept = NULL, *at[3] = {NULL, NULL, NULL};
  node_slot key[3];
  size_t count[3];
  gsl_root_fsolver *solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  size_t N = ehl_graded_intervals(g), half, r = (size_t)g->ext_refine;
  size_t l = r > 1 ? r * g->ext_left : g->ext_left;
  int symmetric;
  if (!solver)
    return EHL_ENOMEM;
  if (r < 1)
    r = 1;
  map_of(g, &mp);
  pin_map(g, &mp);
  mp.target = 0.0;
  F0 = map_F(g->x_min, &mp);
  F1 = map_F(g->x_max, &mp);
  step = (F1 - F0) / (double)g->N;
  /* the extension's ends (none: the domain's) bracket its nodes */
  lo = g->x_min;
  hi = g->x_max;
  if (g->ext_left)
    lo = map_inverse(solver, &mp, F0 - (double)g->ext_left * step,
                     8 * g->x_min * (double)(g->ext_left + 1), g->x_min);
  if (g->ext_right)
    hi = map_inverse(solver, &mp, F1 + (double)g->ext_right * step, g->x_max,
                     8 * g->x_max * (double)(g->ext_right + 1));
  /* a symmetric domain gets mirror-image nodes (the map is odd), solved
   * for the left half: the kernel matrix is then centrosymmetric */
  symmetric = g->x_min == -g->x_max && g->ext_left == g->ext_right &&
              mp.bend == 0 && mp.bend2 == 0; /* a pin bends one side
                                                only */
  if (symmetric)
    lo = -hi;
  /* the places kept from other grids: the domain's, the extensions' */
  {
    node_slot base = {mp, g->x_min, g->x_max, symmetric, 0, 0, 0, 0, NULL, 0};
    size_t el = r * g->ext_left, er = r * g->ext_right;
    key[0] = key[1] = key[2] = base;
    key[0].res = g->N;
    key[1].side = -1;
    key[2].side = 1;
    key[1].base_N = key[2].base_N = g->N;
    key[1].ext = g->ext_left;
    key[2].ext = g->ext_right;
    key[1].res = key[2].res = r;
    count[0] = g->N;
    count[1] = g->ext_left ? el : 0;
    count[2] = g->ext_right ? er : 0;
    if (node_scope > 0 &&
        (kept = malloc((count[0] + count[1] + count[2] + 3) * sizeof *kept)))
      for (int k = 0; k < 3; k++) {
        at[k] = kept + (k == 0 ? 0 : k == 1 ? count[0] + 1
                                            : count[0] + count[1] + 2);
        nodes_lookup(&key[k], count[k], at[k]);
      }
  }
  x[0] = lo;
  x[N] = hi;
  half = symmetric ? N / 2 : N - 1;
  for (size_t i = 1; i <= half && i < N; i++) {
    if (kept && i < l && !isnan(at[1][l - i]))
      x[i] = at[1][l - i]; /* solved on another grid of the map */
    else if (i < l) /* the left extension, r times finer */
      x[i] = map_inverse(solver, &mp,
                         F0 - (double)(l - i) * step / (double)r, lo,
                         g->x_min);
    else if ((mp.bend != 0 || mp.bend2 != 0) && (i == l || i - l == g->N))
      x[i] = i == l ? g->x_min : g->x_max; /* a pinned map's domain ends
                                              (its target there may round
                                              past them) */
    else if (kept && i - l <= g->N && !isnan(at[0][i - l]))
      x[i] = at[0][i - l];
    else if (i - l <= g->N) /* the same bracket for every node and every
                               N: nested bit for bit */
      x[i] = map_inverse(
          solver, &mp,
          F0 + ((double)(i - l) / (double)g->N) * (F1 - F0), g->x_min,
          g->x_max);
    else if (kept && !isnan(at[2][i - l - g->N]))
      x[i] = at[2][i - l - g->N];
    else
      x[i] = map_inverse(solver, &mp,
                         F1 + (double)(i - l - g->N) * step / (double)r,
                         g->x_max, hi);
  }
  if (symmetric) {
    for (size_t i = 1; i <= half; i++)
      x[N - i] = -x[i];
    if (N % 2 == 0)
      x[N / 2] = 0.0;
  }
  gsl_root_fsolver_free(solver);
  for (size_t i = 0; i < N; i++)
    if (!(x[i + 1] > x[i])) {
      free(kept);
      return EHL_EINVAL; /* too many nodes for double precision */
    }
  if (node_scope > 0) {
    double *left = kept ? kept + count[0] + 1 : NULL;
    nodes_keep(&key[0], count[0], x + l);
    if (left && count[1]) { /* from the end out */
      for (size_t j = 0; j <= count[1]; j++)
        left[j] = x[l - j];
      nodes_keep(&key[1], count[1], left);
    }
    if (count[2])
      nodes_keep(&key[2], count[2], x + l + g->N);
  }
  free(kept);
  return EHL_SUCCESS;
}
