/* t-stress.c -- random cases on reused solver objects (issue 7).
 *
 * Each group makes one solver with random options (substrate, uniform,
 * clustered or graded grid, grid size 64..8192, powers of two and odd sizes, rtol,
 * scheme, far field, domain, preconditioner band, Krylov and Newton limits,
 * work budget max_convolutions) for a random Lambda hint,
 * then runs a random sequence of ehl_solve, ehl_solve_continuation and
 * ehl_compute calls at random Lambda (log-uniform in [1e-6, 1e6], or near
 * the current one) and torques T in [-1, 1].  Every case must end either
 *
 *   - converged and verified independently: the film recomputed from the
 *     state with the direct O(n^2) deflection sum (ehl_influence +
 *     ehl_conv_direct + the far-field tail Lambda * tail_shape) agrees with
 *     the library's FFT film to the round-off bound (graded grid: the
 *     kernel matrix's film, checked at nine rows against GSL quadrature of
 *     the piecewise-linear pressure's deflection); the residual of (R),
 *     the boundary rows and the load (L) recomputed here from that film
 *     are within rtol plus the effect of that round-off; h > 0 everywhere;
 *     every reported number finite; or
 *   - with a clean failure: a negative status, converged = 0, a non-empty
 *     message, every reported number finite, the state of ehl_solve
 *     restored bit for bit, after which the same solver object solves again
 *     at its last good Lambda.
 *
 * Counts of the outcomes by substrate, Lambda decade and status are printed
 * as TAP diag lines; the assertions are totals (zero unverified
 * "converged", zero dirty failures, ...), with the first few offending cases
 * printed in full so that they can be replayed.
 *
 * Each group runs in a child process (fork) with an alarm per case, so that
 * a hung or crashed case is counted and the run goes on.
 *
 * Usage: t-stress [CASES [SEED]], or the environment EHL_STRESS_CASES,
 * EHL_STRESS_SEED; EHL_STRESS_SLOW (seconds; slower cases are printed and
 * counted, default 10) and EHL_STRESS_HANG (seconds; the group's process is
 * killed and the case counted as hung, which fails; default 30).  Work is
 * bounded deterministically: each call must stay within its
 * max_convolutions.  Replay one
 * group: EHL_STRESS_GROUP=G runs only group G (each group draws from its own
 * seed, so its options and operations are the same as in the full run).
 * Default: 150 cases (the short run of make check, some seconds); make
 * check-stress runs thousands. */
#define _XOPEN_SOURCE 700 /* fork, mmap, alarm, clock_gettime, M_PI */
#define _DEFAULT_SOURCE   /* MAP_ANONYMOUS (glibc, musl) */

#include <float.h>
#include <math.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "solver_impl.h"
#include "tap.h"

/* ---- random numbers: splitmix64, the same sequence on every platform ---- */

static uint64_t rng_state;

static uint64_t rng_next(void)
{
  uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/* uniform in [0, 1) with 53 random bits */
static double rng_unif(void) { return (double)(rng_next() >> 11) * 0x1p-53; }

static double rng_range(double a, double b) { return a + (b - a) * rng_unif(); }

static double rng_logunif(double a, double b)
{
  return exp(rng_range(log(a), log(b)));
}

static int rng_int(int a, int b) /* uniform in [a, b] */
{
  return a + (int)(rng_next() % (uint64_t)(b - a + 1));
}

/* ---- time and the hang guard -------------------------------------------- */

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* ---- counts ------------------------------------------------------------- */

#define DECADES 12 /* Lambda decades 1e-6 .. 1e6 */
#define NSTATUS 10 /* status + 5: -5..4 */

typedef struct {
  long verified[2][DECADES];           /* substrate x decade             */
  long failed[2][DECADES];             /* clean failures                 */
  long by_status[2][NSTATUS];          /* failures by status code        */
  long by_op[4][2];                    /* op kind x (verified, failed)   */
  long by_grid[4][2];                  /* uniform, clustered, clustered
                                          with the dense preconditioner,
                                          graded x (verified, failed)    */
  long unverified, dirty, nonfinite_conv, nonfinite_fail, not_restored;
  long no_recovery, recoveries, cases, groups, create_failed, slow, hung;
  long crashed, wall_short, over_budget, budget_stops;
  double max_budget_share;
  long worst_newton, reported, reported_wall;
  double max_wall, sum_wall, max_film_rel, max_resid_ratio;
  char max_wall_case[512];
  char current_case[512]; /* what the group's process is doing now */
  /* coverage (EHL_STRESS_COVERAGE): the bars of c, A, B, E, h_min, h0 of
   * successful ehl_compute results against a solve on 4n and a 4x domain */
  long cov_values, cov_covered, cov_cases, cov_skipped;
  double cov_worst, cov_ratio[4096];
  char cov_worst_case[512];
} counts;

/* In shared memory: each group runs in a child process (a hung or crashed
 * group is then counted, and the run goes on). */
static counts *cnt;
static int cur_grid; /* the current group's node placement */
static long slow_limit = 10, hang_limit = 30; /* seconds */
#define MAX_REPORTS 20

static int decade_of(double Lambda)
{
  int d = (int)floor(log10(Lambda)) + 6;
  return d < 0 ? 0 : d >= DECADES ? DECADES - 1 : d;
}

/* Print an offending case (at most MAX_REPORTS in all, and at most 3 of
 * the wall_s kind, which would crowd out the others). */
static void report(const char *what, const char *why)
{
  if (strncmp(what, "wall_s", 6) == 0 && cnt->reported_wall++ >= 3)
    return;
  if (cnt->reported++ < MAX_REPORTS)
    diag("%s: %s -- %s", what, why, cnt->current_case);
}

/* ---- the reported numbers must all be finite ---------------------------- */

static const char *nonfinite_field(const ehl_result *r)
{
#define EST(f)                                                               \
  if (!isfinite(r->f.value) || !isfinite(r->f.error))                         \
    return #f;
  EST(c) EST(A) EST(B) EST(E) EST(h_min) EST(x_h_min) EST(h0) EST(p_max)
  EST(x_p_max) EST(Omega) EST(lambda) EST(D)
#undef EST
#define SCA(f)                                                               \
  if (!isfinite(r->f))                                                       \
    return #f;
  SCA(Lambda) SCA(T) SCA(load_error) SCA(flux_error) SCA(x_min) SCA(x_max)
  SCA(residual) SCA(observed_order) SCA(wall_s)
#undef SCA
  return NULL;
}

/* ---- the independent verification --------------------------------------- */

/* The graded grid (no FFT grid under it): the face widths from the nodes;
 * thick, the film at every node from the library's kernel matrix, checked
 * at up to GRADED_ROWS rows (the ends, the contact edges and the centre
 * among them) against GSL quadrature of (2/pi) Int ln|x_i - s| p(s) ds of
 * the piecewise-linear pressure, interval by interval (QAGS where x_i is
 * an end of the interval).  The round-off bound b of each film value: the
 * row sum's n eps sum |K p|, plus the quadrature's own estimate where the
 * row was checked, plus 4 eps of the terms of h = x^2 - c - delta. */
#define GRADED_ROWS 9

typedef struct {
  double x, a, b, pa, pb;
} interval_params;

static double log_times_p(double t, void *data)
{
  const interval_params *q = data;
  double w = (t - q->a) / (q->b - q->a);
  return log(fabs(q->x - t)) * ((1 - w) * q->pa + w * q->pb);
}

/* the linear pressure alone: QAWS supplies the weight ln(t - a) or
 * ln(b - t) where x_i is an end of the interval */
static double p_linear(double t, void *data)
{
  const interval_params *q = data;
  double w = (t - q->a) / (q->b - q->a);
  return (1 - w) * q->pa + w * q->pb;
}

/* Int_a^b ln|x - t| p(t) dt; GSL's status, *v and *ve filled */
static int interval_integral(interval_params *q, gsl_integration_workspace *w,
                             gsl_integration_qaws_table *tab, double *v,
                             double *ve)
{
  if (q->x == q->a || q->x == q->b) {
    gsl_function f = {p_linear, q};
    gsl_integration_qaws_table_set(tab, 0, 0, q->x == q->a, q->x == q->b);
    return gsl_integration_qaws(&f, q->a, q->b, tab, 1e-300, 1e-13, w->limit,
                                w, v, ve);
  } else {
    gsl_function f = {log_times_p, q};
    return gsl_integration_qag(&f, q->a, q->b, 1e-300, 1e-13, w->limit,
                               GSL_INTEG_GAUSS31, w, v, ve);
  }
}

static int verify_graded_film(ehl_solver *s, double Lambda, double *hd,
                              double *b, double *dxf, double *pmax,
                              char *why, size_t whylen)
{
  const size_t n = s->n;
  const double *u = N_VGetArrayPointer(s->u), *p = u, c = ehl_state_c(s, u);
  const double eps = DBL_EPSILON;
  const int thick = s->opt.problem.substrate == EHL_THICK;
  size_t rows[GRADED_ROWS];
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  gsl_integration_qaws_table *tab = gsl_integration_qaws_table_alloc(0, 0, 0, 0);
  int rc = 1;
  *pmax = 0;
  for (size_t i = 0; i + 1 < n; i++) {
    dxf[i] = s->x[i + 1] - s->x[i];
    if (!(dxf[i] > 0)) {
      snprintf(why, whylen, "graded nodes %zu, %zu not increasing", i, i + 1);
      goto done;
    }
  }
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(p[i])) {
      snprintf(why, whylen, "p[%zu] = %g", i, p[i]);
      goto done;
    }
    *pmax = fmax(*pmax, fabs(p[i]));
  }
  if (!isfinite(c) || !w || !tab) {
    snprintf(why, whylen, "c = %g (or no GSL workspace)", c);
    goto done;
  }
  if (!thick) {
    for (size_t i = 0; i < n; i++) {
      hd[i] = s->x2[i] - c + p[i];
      b[i] = 4 * eps * (s->x2[i] + fabs(c) + fabs(p[i]));
    }
    rc = 0;
    goto done;
  }
  for (size_t i = 0; i < n; i++) {
    double d = 0, mag = 0,
           tail = s->opt.problem.farfield ? Lambda * s->tail_shape[i] : 0.0;
    for (size_t j = 0; j < n; j++) {
      d += s->kmat[i * n + j] * p[j];
      mag += fabs(s->kmat[i * n + j] * p[j]);
    }
    d += tail;
    hd[i] = s->x2[i] - c - d;
    b[i] = (double)n * eps * mag +
           4 * eps * (s->x2[i] + fabs(c) + fabs(tail) + fabs(d));
  }
  /* rows to check: both ends, the nodes nearest -1, 0, 1, and between */
  for (int k = 0; k < GRADED_ROWS; k++)
    rows[k] = (size_t)((double)k / (GRADED_ROWS - 1) * (double)(n - 1));
  for (int k = 0; k < 3; k++) {
    double target = k - 1.0;
    size_t best = 0;
    for (size_t i = 0; i < n; i++)
      if (fabs(s->x[i] - target) < fabs(s->x[best] - target))
        best = i;
    rows[1 + 3 * k] = best;
  }
  for (int k = 0; k < GRADED_ROWS; k++) {
    size_t i = rows[k];
    double sum = 0, err = 0, mag = 0, tail, d;
    for (size_t e = 0; e + 1 < n; e++) {
      interval_params q = {s->x[i], s->x[e], s->x[e + 1], p[e], p[e + 1]};
      double v = 0, ve = 0;
      /* a tolerance GSL cannot reach still returns its value and error
       * estimate, which the allowance below includes */
      int st = interval_integral(&q, w, tab, &v, &ve);
      if (!isfinite(v) || !isfinite(ve) ||
          (st != GSL_SUCCESS && st != GSL_EROUND && st != GSL_ETOL &&
           st != GSL_EMAXITER)) {
        snprintf(why, whylen, "quadrature of row %zu interval %zu: %s", i, e,
                 gsl_strerror(st));
        goto done;
      }
      sum += v;
      err += ve;
      mag += fabs(v);
    }
    tail = s->opt.problem.farfield ? Lambda * s->tail_shape[i] : 0.0;
    d = 2 / M_PI * sum + tail;
    {
      double hq = s->x2[i] - c - d, diff = fabs(hq - hd[i]);
      double allow = b[i] + 2 / M_PI * (err + 64 * eps * mag);
      if (!(diff <= allow)) {
        snprintf(why, whylen,
                 "graded film at node %zu (x = %.17g): kernel matrix %.17g, "
                 "quadrature %.17g differ by %.2e > %.2e",
                 i, s->x[i], hd[i], hq, diff, allow);
        goto done;
      }
      b[i] = allow;
    }
  }
  rc = 0;
done:
  gsl_integration_workspace_free(w);
  gsl_integration_qaws_table_free(tab);
  return rc;
}

/* Check the converged state of s at Lambda with rtol; 0 if verified, else
 * why in *why.  Work arrays are allocated per call (n <= 8192). */
static int verify_state(ehl_solver *s, double Lambda, double rtol, char *why,
                        size_t whylen, double *roundoff)
{
  const size_t n = s->n, nu = s->nu; /* nodes; points of the FFT grid */
  const double *u = N_VGetArrayPointer(s->u), *p = u, c = ehl_state_c(s, u);
  const int thick = s->opt.problem.substrate == EHL_THICK;
  const double eps = DBL_EPSILON, dx = s->dx;
  const double load = thick ? M_PI / 2 : 4.0 / 3; /* eq. (L) */
  double *K = malloc(nu * sizeof *K), *dd = malloc(nu * sizeof *dd);
  double *pu = malloc(nu * sizeof *pu), *dxf = malloc(n * sizeof *dxf);
  double *hd = malloc(n * sizeof *hd), *hf = malloc(n * sizeof *hf);
  double *b = malloc(n * sizeof *b);
  size_t *iu = malloc(n * sizeof *iu);
  double pmax = 0, ksum = 0, film_rel = 0, worst_ratio = 0, hmin = INFINITY;
  double pL = 0, pR = 0, sum, Qprev = 0, magprev = 0, dQprev = 0;
  int rc = 1;

  why[0] = '\0';
  *roundoff = 0.0; /* the largest round-off allowance of a row */
  if (!K || !dd || !pu || !dxf || !hd || !hf || !b || !iu) {
    snprintf(why, whylen, "out of memory in the test");
    goto done;
  }
  if (s->opt.tuning.grid == EHL_GRID_GRADED) {
    rc = verify_graded_film(s, Lambda, hd, b, dxf, &pmax, why, whylen);
    if (rc)
      goto done;
    rc = 1;
    goto film_known;
  }
  /* the nodes' places on the uniform grid (all of it for EHL_GRID_UNIFORM;
   * a subset of its n_u points for EHL_GRID_CLUSTERED), and the face widths */
  for (size_t i = 0; i < n; i++) {
    double k = nearbyint((s->x[i] - s->x_min) / dx);
    iu[i] = (size_t)k;
    if (!(k >= 0 && k < (double)nu && fabs(s->x_min + k * dx - s->x[i]) <=
                                          1e-9 * dx) ||
        (i > 0 && iu[i] <= iu[i - 1])) {
      snprintf(why, whylen, "node %zu at x = %.17g is not on the uniform "
               "grid of spacing %.17g", i, s->x[i], dx);
      goto done;
    }
  }
  for (size_t i = 0; i + 1 < n; i++)
    dxf[i] = (double)(iu[i + 1] - iu[i]) * dx;
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(p[i])) {
      snprintf(why, whylen, "p[%zu] = %g", i, p[i]);
      goto done;
    }
    pmax = fmax(pmax, fabs(p[i]));
  }
  if (!isfinite(c)) {
    snprintf(why, whylen, "c = %g", c);
    goto done;
  }
  /* the film, from the direct O(n^2) sum (thick) or (W) (thin) */
  if (thick) {
    /* FFT round-off is eps log2 m times ||khat||_inf ||p||_2 (max |khat|
     * <= sum |K| over the circulant, ||p||_2 <= sqrt(n) max|p|); the direct
     * sum's is gamma_n = n eps times sum |K p|: so the two films agree to
     * (n + 5 sqrt(n) log2(2n)) eps sum|K| max|p| at every node. */
    /* On the clustered grid the pressure is piecewise linear between the
     * nodes: its values at every uniform point are summed directly, and
     * the deflection at a node is that sum at its point.  Interpolation
     * adds at most 2 eps max|p| per value. */
    double film_eps;
    for (size_t i = 0; i + 1 < n; i++)
      for (size_t k = iu[i]; k < iu[i + 1]; k++) {
        double t = (double)(k - iu[i]) / (double)(iu[i + 1] - iu[i]);
        pu[k] = (1 - t) * p[i] + t * p[i + 1];
      }
    pu[iu[n - 1]] = p[n - 1];
    ehl_influence(nu, dx, K);
    ehl_conv_direct(nu, K, pu, dd);
    ksum = fabs(K[0]);
    for (size_t k = 1; k < nu; k++)
      ksum += 2 * fabs(K[k]);
    film_eps = ((double)nu + 5 * sqrt((double)nu) * log2(2.0 * nu) +
                (n < nu ? 2 : 0)) * eps;
    for (size_t i = 0; i < n; i++) {
      double tail = s->opt.problem.farfield ? Lambda * s->tail_shape[i] : 0.0;
      double d = dd[iu[i]] + tail;
      hd[i] = s->x2[i] - c - d;
      b[i] = film_eps * ksum * pmax +
             4 * eps * (s->x2[i] + fabs(c) + fabs(tail) + fabs(d));
    }
  } else {
    for (size_t i = 0; i < n; i++) {
      hd[i] = s->x2[i] - c + p[i];
      b[i] = 4 * eps * (s->x2[i] + fabs(c) + fabs(p[i]));
    }
  }
film_known:
  /* the library's film of the same state (FFT for the thick substrate) */
  ehl_solver_profile(s, NULL, NULL, hf, NULL);
  for (size_t i = 0; i < n; i++) {
    double d = fabs(hf[i] - hd[i]);
    hmin = fmin(hmin, hd[i]);
    if (!(d <= b[i])) {
      snprintf(why, whylen,
               "film at node %zu: FFT %.17g direct %.17g differ by %.2e > "
               "round-off bound %.2e",
               i, hf[i], hd[i], d, b[i]);
      goto done;
    }
    if (b[i] > 0)
      film_rel = fmax(film_rel, d / b[i]);
  }
  if (!(hmin > 0)) {
    snprintf(why, whylen, "film from the direct sum not positive: min %.3e",
             hmin);
    goto done;
  }
  /* boundary rows: the far-field pressures */
  ehl_boundary_pressure(s, Lambda, c, &pL, &pR, NULL, NULL);
  {
    double rb = fmax(fabs(p[0] - pL), fabs(p[n - 1] - pR)) / fmax(pmax, 1e-300);
    if (!(rb <= rtol + 4 * eps)) {
      snprintf(why, whylen, "boundary row %.3e > rtol %.1e", rb, rtol);
      goto done;
    }
  }
  /* flux rows of (R), relative to the size of the flux terms, from the
   * direct-sum film.  The film's round-off b changes face i's flux by at
   * most dQ_i = 1.5 (h_i^2 b_i + h_{i+1}^2 b_{i+1}) |p'| + Lambda
   * (weights . b): allowed on top of rtol, with 16 eps for the sums. */
  for (size_t i = 0; i + 1 < n; i++) {
    double a0 = 0, a1 = 0.5, a2 = 0.5, H3, g, hc, Q, mag, dQ;
    if (s->opt.tuning.scheme == EHL_UPWIND1) {
      a1 = 1, a2 = 0;
    } else if (s->opt.tuning.scheme == EHL_UPWIND2 && i >= 1) {
      /* h extrapolated linearly from nodes i-1, i to the face's midpoint:
       * (3 h_i - h_{i-1}) / 2 on the uniform grid */
      double r = 0.5 * dxf[i] / dxf[i - 1];
      a0 = -r, a1 = 1 + r, a2 = 0;
    }
    H3 = 0.5 * (hd[i] * hd[i] * hd[i] + hd[i + 1] * hd[i + 1] * hd[i + 1]);
    if (s->opt.tuning.scheme == EHL_MIDPOINT) { /* central, face film cubed */
      double hm = 0.5 * (hd[i] + hd[i + 1]);
      H3 = hm * hm * hm;
    }
    g = (p[i + 1] - p[i]) / dxf[i];
    hc = (i >= 1 ? a0 * hd[i - 1] : 0) + a1 * hd[i] + a2 * hd[i + 1];
    Q = H3 * g - Lambda * hc;
    mag = fabs(H3 * g) + fabs(Lambda * hc);
    /* (the rounding of p_{i+1} - p_i is the other part: 2 eps |p| over
     * the face, which the graded grid's finest cells make count) */
    dQ = 1.5 * (hd[i] * hd[i] * b[i] + hd[i + 1] * hd[i + 1] * b[i + 1]) *
             fabs(g) * (1 + 1e-6) +
         H3 * 2 * eps * (fabs(p[i]) + fabs(p[i + 1])) / dxf[i] +
         Lambda * ((i >= 1 ? fabs(a0) * b[i - 1] : 0) + a1 * b[i] + a2 * b[i + 1]);
    if (i >= 1) {
      double r = fabs(Q - Qprev) / (mag + magprev);
      double allow = rtol + (dQ + dQprev) / (mag + magprev) + 16 * eps;
      if (!(r <= allow)) {
        snprintf(why, whylen,
                 "flux row %zu: relative imbalance %.3e > rtol %.1e + "
                 "round-off %.2e",
                 i, r, rtol, allow - rtol);
        goto done;
      }
      worst_ratio = fmax(worst_ratio, r / allow);
      *roundoff = fmax(*roundoff, allow - rtol);
    }
    Qprev = Q;
    magprev = mag;
    dQprev = dQ;
  }
  /* load (L): trapezoid plus the tails' load Lambda/6 (1/XL^2 - 1/XR^2) of
   * p ~ -+Lambda/(3 x^3) beyond the domain (doc/model.md sec. 4) */
  sum = 0.0;
  if (s->opt.tuning.grid == EHL_GRID_GRADED && !thick && (n - 1) % 2 == 0)
    /* the thin graded grid's load is Simpson's rule on pairs of intervals,
     * exact for quadratics (solver.c) */
    for (size_t i = 0; i + 2 < n; i += 2) {
      double h0 = dxf[i], h1 = dxf[i + 1], H = h0 + h1;
      sum += H / 6 * ((2 - h1 / h0) * p[i] + H * H / (h0 * h1) * p[i + 1] +
                      (2 - h0 / h1) * p[i + 2]);
    }
  else
    for (size_t i = 0; i + 1 < n; i++)
      sum += 0.5 * (p[i] + p[i + 1]) * dxf[i];
  if (s->opt.problem.farfield)
    sum += Lambda / 6 *
           (1 / (s->x_min * s->x_min) - 1 / (s->x_max * s->x_max));
  {
    double rl = fabs(sum - load) / load;
    /* summation round-off: n eps max|p| (x_max - x_min) / load */
    double allow = rtol + (double)n * eps * pmax * (s->x_max - s->x_min) / load;
    if (!(rl <= allow)) {
      snprintf(why, whylen, "load: |Int p - %.6f| / load = %.3e > %.2e",
               load, rl, allow);
      goto done;
    }
  }
  cnt->max_film_rel = fmax(cnt->max_film_rel, film_rel);
  cnt->max_resid_ratio = fmax(cnt->max_resid_ratio, worst_ratio);
  rc = 0;
done:
  free(K);
  free(dd);
  free(pu);
  free(dxf);
  free(iu);
  free(hd);
  free(hf);
  free(b);
  return rc;
}

/* ---- one group: a solver and a random sequence of operations ------------ */

/* The coverage figures of t-coverage over the random ehl_compute results
 * (make check-stress sets EHL_STRESS_COVERAGE): the reference is the same
 * call on a grid 4x finer and a domain 4x longer; skipped where that grid
 * is not allowed or its solve fails. */
static int coverage_on = -1;

static void coverage(const ehl_options *oc, double Lambda, double T,
                     const ehl_result *r)
{
  ehl_options of = *oc;
  ehl_result f;
  const ehl_estimate *a[6] = {&r->c, &r->A, &r->B, &r->E, &r->h_min, &r->h0};
  const ehl_estimate *b[6] = {&f.c, &f.A, &f.B, &f.E, &f.h_min, &f.h0};
  if (coverage_on < 0) {
    const char *v = getenv("EHL_STRESS_COVERAGE");
    coverage_on = v && *v && strcmp(v, "0") != 0;
  }
  if (!coverage_on)
    return;
  of.tuning.n = 4 * r->n;
  of.driver.max_n = of.tuning.n;
  of.problem.x_min = 4 * r->x_min;
  of.problem.x_max = 4 * r->x_max;
  if ((of.tuning.grid == EHL_GRID_GRADED && of.problem.substrate == EHL_THICK &&
       of.tuning.n > EHL_GRADED_MAX_N) ||
      of.tuning.n > ((size_t)1 << 20) ||
      ehl_compute(&of, Lambda, T, &f) != EHL_SUCCESS) {
    cnt->cov_skipped++;
    return;
  }
  cnt->cov_cases++;
  for (int k = 0; k < 6; k++) {
    double diff = fabs(a[k]->value - b[k]->value), bars = a[k]->error +
                                                          b[k]->error;
    double miss = bars > 0 ? diff / bars : INFINITY;
    cnt->cov_covered += diff <= bars;
    if (cnt->cov_values < 4096)
      cnt->cov_ratio[cnt->cov_values] = a[k]->error / fmax(diff, b[k]->error);
    cnt->cov_values++;
    if (miss > cnt->cov_worst) {
      cnt->cov_worst = miss;
      snprintf(cnt->cov_worst_case, sizeof cnt->cov_worst_case, "%.480s, %s",
               cnt->current_case,
               k == 0 ? "c" : k == 1 ? "A" : k == 2 ? "B" : k == 3 ? "E"
               : k == 4 ? "h_min" : "h0");
    }
  }
}

static int cmp_double(const void *x, const void *y)
{
  double a = *(const double *)x, b = *(const double *)y;
  return a < b ? -1 : a > b;
}

enum { OP_SOLVE, OP_CONTINUATION, OP_COMPUTE, OP_RECOVER };
static const char *op_name[] = {"ehl_solve", "ehl_solve_continuation",
                                "ehl_compute", "recovery"};

typedef struct {
  ehl_options o;
  double hint;
  int ops;
} group_plan;

static size_t random_size(void)
{
  if (rng_unif() < 0.5)
    return (size_t)1 << rng_int(6, 13); /* 64 .. 8192 */
  return (size_t)rng_logunif(64, 8192) | 1; /* odd */
}

static void random_options(group_plan *g)
{
  ehl_options *o = &g->o;
  ehl_options_default(o);
  o->problem.substrate = rng_unif() < 0.5 ? EHL_THICK : EHL_THIN;
  o->tuning.n = random_size();
  o->tuning.rtol = rng_logunif(1e-13, 1e-6);
  if (rng_unif() < 0.2)
    o->tuning.scheme = rng_unif() < 0.5 ? EHL_CENTRAL : EHL_UPWIND1;
  if (rng_unif() < 0.1)
    o->problem.farfield = 0;
  if (rng_unif() < 0.15)
    o->tuning.precond_band = rng_int(0, 16);
  if (rng_unif() < 0.1) /* off, or hats on either grid (coarse.c) */
    o->tuning.precond_coarse = rng_int(0, 128);
  if (rng_unif() < 0.1)
    o->tuning.krylov_dim = rng_int(5, 60);
  if (rng_unif() < 0.1)
    o->tuning.max_newton = rng_int(1, 20);
  g->hint = rng_logunif(1e-6, 1e6);
  {
    double u = rng_unif();
    if (u < 0.1) {
      o->problem.domain_factor = rng_range(2, 64);
    } else if (u < 0.15) {
      o->problem.x_min = -rng_range(1.1, 60);
      o->problem.x_max = rng_range(1.1, 60);
    }
  }
  g->ops = rng_int(1, 6);
  /* every call is bounded by its work budget (ehl.h): a case that cannot
   * converge ends after at most this many convolutions.  At n = 8192 with a
   * 40-vector Krylov basis one costs up to 1.6 ms here (measured, Gram-
   * Schmidt dominating), so 1e4 of them stay well inside EHL_STRESS_HANG */
  o->tuning.max_convolutions = (long)rng_logunif(1e3, 1e4);
  /* the graded grid: n intervals, n + 1 nodes; thick at most 1024 (its
   * dense LU), a third of them near dry */
  if (rng_unif() < 0.25) {
    o->tuning.grid = EHL_GRID_GRADED;
    if (o->problem.substrate == EHL_THICK && o->tuning.n > 1024)
      o->tuning.n = 1024;
    if (rng_unif() < 0.33)
      g->hint = rng_logunif(1e-12, 1e-4);
    return;
  }
  /* n is then the intervals of the FFT grid; the nodes are fewer */
  if (rng_unif() < 0.3) {
    o->tuning.grid = EHL_GRID_CLUSTERED;
    /* half of them plan for no finer grid: below Lambda = 1/2 (thick)
     * that gives the coarse contact and the dense preconditioner, and half
     * of those thick groups are put near dry, where it matters */
    if (rng_unif() < 0.5) {
      o->driver.max_n = o->tuning.n;
      if (o->problem.substrate == EHL_THICK && rng_unif() < 0.5) {
        g->hint = rng_logunif(1e-6, 1e-3);
        o->tuning.n = (size_t)1 << rng_int(11, 13);
        o->driver.max_n = o->tuning.n;
      }
    }
  }
}

static void describe(char *buf, size_t len, long group, int k, int op,
                     const ehl_options *o, double Lambda, double T)
{
  snprintf(buf, len,
           "group %ld op %d %s %s %s n=%zu Lambda=%.17g T=%.17g rtol=%.3g "
           "scheme=%d farfield=%d band=%d coarse=%d krylov=%d max_newton=%d "
           "domain_factor=%.17g x=[%.17g, %.17g] tol=%.3g max_n=%zu "
           "max_convolutions=%ld",
           group, k, op_name[op],
           o->problem.substrate == EHL_THICK ? "thick" : "thin",
           o->tuning.grid == EHL_GRID_CLUSTERED ? "clustered"
           : o->tuning.grid == EHL_GRID_GRADED  ? "graded"
                                                : "uniform",
           o->tuning.n, Lambda, T, o->tuning.rtol, (int)o->tuning.scheme,
           o->problem.farfield, o->tuning.precond_band,
           o->tuning.precond_coarse, o->tuning.krylov_dim, o->tuning.max_newton,
           o->problem.domain_factor, o->problem.x_min, o->problem.x_max,
           o->driver.tol, o->driver.max_n, o->tuning.max_convolutions);
}

/* Tally one finished case; returns 1 if it was verified or cleanly failed. */
static int tally(int op, int rc, const ehl_result *r, ehl_solver *state,
                 double Lambda, double rtol, long budget, int substrate,
                 double wall)
{
  char why[512];
  const char *bad = nonfinite_field(r);
  int d = decade_of(Lambda), good = 1;
  double roundoff = 0.0;
  cnt->cases++;
  cnt->sum_wall += wall;
  if (wall > cnt->max_wall) {
    cnt->max_wall = wall;
    snprintf(cnt->max_wall_case, sizeof cnt->max_wall_case, "%s", cnt->current_case);
  }
  if (r->newton_iterations > cnt->worst_newton)
    cnt->worst_newton = r->newton_iterations;
  if (!(r->total_convolutions >= 0 && r->total_convolutions <= budget)) {
    char msg[96];
    snprintf(msg, sizeof msg, "%ld convolutions, max_convolutions %ld",
             r->total_convolutions, budget);
    report("over its work budget", msg);
    cnt->over_budget++;
  } else if ((double)r->total_convolutions / (double)budget >
             cnt->max_budget_share) {
    cnt->max_budget_share = (double)r->total_convolutions / (double)budget;
  }
  if (strstr(r->message, "work limit"))
    cnt->budget_stops++;
  if (wall > (double)slow_limit) {
    char msg[64];
    snprintf(msg, sizeof msg, "%.1f s > %ld s", wall, slow_limit);
    report("slow case", msg);
    cnt->slow++;
  }
  /* ehl.h: wall_s is the wall time of the whole call */
  if (!bad && !(r->wall_s >= 0.5 * wall - 0.005 && r->wall_s <= wall + 1e-3)) {
    char msg[96];
    snprintf(msg, sizeof msg, "reported wall_s %.3f s, measured %.3f s",
             r->wall_s, wall);
    report("wall_s is not the time of the call", msg);
    cnt->wall_short++;
  }
  if (bad) {
    char msg[64];
    snprintf(msg, sizeof msg, "%s is not finite (status %d)", bad, rc);
    report("non-finite number in the result", msg);
    if (r->converged)
      cnt->nonfinite_conv++;
    else
      cnt->nonfinite_fail++;
    good = 0;
  }
  if (rc == EHL_SUCCESS || (rc == EHL_EACCURACY && r->converged)) {
    if (!r->converged) {
      report("success without converged = 1", "");
      cnt->unverified++;
      good = 0;
    } else if (!state) {
      report("converged but no state to verify", "");
      cnt->unverified++;
      good = 0;
    } else if (verify_state(state, Lambda, rtol, why, sizeof why,
                            &roundoff) != 0) {
      report("unverified converged result", why);
      cnt->unverified++;
      good = 0;
    } else if (!(r->residual <= rtol + roundoff)) {
      /* ehl.h: converged means residual <= rtol plus its round-off level */
      snprintf(why, sizeof why, "reported residual %.3e > rtol %.1e + "
               "round-off %.1e", r->residual, rtol, roundoff);
      report("unverified converged result", why);
      cnt->unverified++;
      good = 0;
    }
    if (good && rc == EHL_SUCCESS) {
      cnt->verified[substrate][d]++;
      cnt->by_grid[cur_grid][0]++;
      cnt->by_op[op][0]++;
      return 1;
    }
  }
  if (rc == EHL_SUCCESS)
    return 0;
  /* a failure: negative status, a message; converged only for EACCURACY */
  if (!(rc < 0 && rc >= -5) || r->message[0] == '\0' ||
      (r->converged && rc != EHL_EACCURACY)) {
    snprintf(why, sizeof why, "status %d converged %d message '%s'", rc,
             r->converged, r->message);
    report("dirty failure", why);
    cnt->dirty++;
    good = 0;
  }
  if (rc + 5 >= 0 && rc + 5 < NSTATUS)
    cnt->by_status[substrate][rc + 5]++;
  cnt->by_grid[cur_grid][1]++;
  cnt->failed[substrate][d]++;
  cnt->by_op[op][1]++;
  return good;
}

static void run_group(long group, group_plan *g)
{
  ehl_solver *s = NULL;
  ehl_result r;
  double *saved = NULL, good_Lambda = 0, Lambda = g->hint, T, t0, wall;
  double wall_compute = -1;
  int rc, have_good = 0, thick = g->o.problem.substrate == EHL_THICK;
  size_t n;

  cur_grid = g->o.tuning.grid == EHL_GRID_GRADED
                 ? 3
                 : g->o.tuning.grid == EHL_GRID_CLUSTERED;
  describe(cnt->current_case, sizeof cnt->current_case, group, 0, OP_CONTINUATION, &g->o,
           g->hint, 0.0);
  rc = ehl_solver_create(&g->o, g->hint, &s);
  if (rc != EHL_SUCCESS) {
    char why[64];
    snprintf(why, sizeof why, "ehl_solver_create returned %d", rc);
    report("valid options refused", why);
    cnt->create_failed++;
    return;
  }
  n = ehl_solver_size(s);
  if (s->pc.dense && !s->graded)
    cur_grid = 2;
  saved = malloc((n + 1) * sizeof *saved);
  for (int k = 0; k < g->ops; k++) {
    int op;
    double u = rng_unif(), rtol = g->o.tuning.rtol;
    ehl_solver *state = s;
    ehl_family *family = NULL;
    /* the first operation: a continuation to the hint */
    if (k == 0)
      op = OP_CONTINUATION, Lambda = g->hint;
    else if (u < 0.35)
      op = OP_SOLVE, Lambda = Lambda * pow(10.0, rng_range(-1, 1));
    else if (u < 0.5)
      op = OP_SOLVE, Lambda = rng_logunif(1e-6, 1e6);
    else if (u < 0.7)
      op = OP_CONTINUATION, Lambda = Lambda * pow(10.0, rng_range(-2, 2));
    else if (u < 0.9)
      op = OP_CONTINUATION, Lambda = rng_logunif(1e-6, 1e6);
    else
      op = OP_COMPUTE, Lambda = rng_logunif(1e-6, 1e6);
    Lambda = fmin(fmax(Lambda, 1e-6), 1e6);
    T = rng_range(-1, 1);
    describe(cnt->current_case, sizeof cnt->current_case, group, k, op, &g->o, Lambda,
             T);
    memcpy(saved, N_VGetArrayPointer(s->u), (n + 1) * sizeof *saved);
    memset(&r, 0xff, sizeof r); /* garbage in: every field must be written */
    wall_compute = -1;
    alarm((unsigned)hang_limit);
    t0 = now_s();
    if (op == OP_SOLVE) {
      rc = ehl_solve(s, Lambda, T, &r);
    } else if (op == OP_CONTINUATION) {
      rc = ehl_solve_continuation(s, Lambda, T, &r);
    } else {
      ehl_options oc = g->o;
      if (rng_unif() < 0.5) {
        oc.tuning.n = 0; /* automatic refinement to tol, within max_n */
        oc.driver.tol = rng_logunif(1e-9, 1e-2);
        oc.driver.max_n = (size_t)1 << rng_int(8, 13);
      }
      describe(cnt->current_case, sizeof cnt->current_case, group, k, op, &oc, Lambda,
               T);
      rc = ehl_family_create(&oc, &family);
      if (rc == EHL_SUCCESS)
        rc = ehl_family_compute(family, Lambda, T, &r);
      state = (ehl_solver *)ehl_family_finest(family);
      rtol = oc.tuning.rtol;
      if (rc == EHL_SUCCESS) {
        wall_compute = now_s() - t0; /* the reference's time is not its */
        alarm((unsigned)(16 * hang_limit)); /* the reference: 4n */
        coverage(&oc, Lambda, T, &r);
      }
    }
    wall = wall_compute >= 0 ? wall_compute : now_s() - t0;
    alarm(0);
    /* an ehl_compute result's numbers are extrapolated; its finest grid's
     * state is what gets verified */
    tally(op, rc, &r,
          rc == EHL_SUCCESS || (rc == EHL_EACCURACY && r.converged) ? state
                                                                    : NULL,
          Lambda, rtol, g->o.tuning.max_convolutions, thick ? 0 : 1, wall);
    ehl_family_free(family);
    if (op == OP_COMPUTE) {
      continue; /* s untouched */
    }
    if (rc == EHL_SUCCESS) {
      have_good = 1;
      good_Lambda = Lambda;
      continue;
    }
    /* failure of ehl_solve: the previous state must be back, bit for bit */
    if (op == OP_SOLVE &&
        memcmp(saved, N_VGetArrayPointer(s->u), (n + 1) * sizeof *saved) != 0) {
      report("state not restored after a failed ehl_solve", "");
      cnt->not_restored++;
    }
    if (!have_good) {
      Lambda = g->hint;
      continue; /* the first continuation failed: nothing to come back to */
    }
    /* recovery: the same object solves at its last good Lambda */
    Lambda = good_Lambda;
    describe(cnt->current_case, sizeof cnt->current_case, group, k, OP_RECOVER, &g->o,
             Lambda, 0.0);
    alarm((unsigned)hang_limit);
    t0 = now_s();
    rc = ehl_solve_continuation(s, Lambda, 0.0, &r);
    wall = now_s() - t0;
    alarm(0);
    cnt->recoveries++;
    if (rc != EHL_SUCCESS ||
        !tally(OP_RECOVER, rc, &r, s, Lambda, g->o.tuning.rtol,
               g->o.tuning.max_convolutions, thick ? 0 : 1, wall)) {
      char why[300];
      snprintf(why, sizeof why, "status %d: %s", rc, r.message);
      report("no recovery after a failure", why);
      cnt->no_recovery++;
    }
  }
  free(saved);
  ehl_solver_free(s);
}

static long env_or_arg(int argc, char **argv, int i, const char *env, long def)
{
  const char *v = i < argc ? argv[i] : getenv(env);
  return v && *v ? strtol(v, NULL, 10) : def;
}

/* Run group g in a child process with SIGALRM's default action as the
 * hang guard (run_group arms it for each case); a hung or crashed group is
 * counted and the run continues. */
static void run_group_isolated(long group, group_plan *g)
{
  pid_t pid;
  int wstatus = 0;
  fflush(stdout);
  pid = fork();
  if (pid < 0) {
    run_group(group, g); /* no fork: run here, a hang ends the run */
    return;
  }
  if (pid == 0) {
    run_group(group, g);
    fflush(stdout);
    _exit(0);
  }
  while (waitpid(pid, &wstatus, 0) < 0)
    ;
  if (WIFSIGNALED(wstatus) && WTERMSIG(wstatus) == SIGALRM) {
    char why[64];
    snprintf(why, sizeof why, "no answer within %ld s", hang_limit);
    report("hung case", why);
    cnt->hung++;
    cnt->cases++;
  } else if (!WIFEXITED(wstatus) || WEXITSTATUS(wstatus) != 0) {
    char why[64];
    if (WIFSIGNALED(wstatus))
      snprintf(why, sizeof why, "killed by signal %d", WTERMSIG(wstatus));
    else
      snprintf(why, sizeof why, "exit status %d", WEXITSTATUS(wstatus));
    report("crashed case", why);
    cnt->crashed++;
    cnt->cases++;
  }
}

int main(int argc, char **argv)
{
  long cases = env_or_arg(argc, argv, 1, "EHL_STRESS_CASES", 150);
  long seed = env_or_arg(argc, argv, 2, "EHL_STRESS_SEED", 20240607);
  long only = env_or_arg(0, NULL, 0, "EHL_STRESS_GROUP", -1);
  double t_start = now_s();
  gsl_set_error_handler_off(); /* the quadrature's statuses are checked */

  slow_limit = env_or_arg(0, NULL, 0, "EHL_STRESS_SLOW", slow_limit);
  hang_limit = env_or_arg(0, NULL, 0, "EHL_STRESS_HANG", hang_limit);
  cnt = mmap(NULL, sizeof *cnt, PROT_READ | PROT_WRITE,
             MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (cnt == MAP_FAILED) {
    printf("Bail out! mmap of the shared counts failed\n");
    return 1;
  }
  memset(cnt, 0, sizeof *cnt);
  diag("seed %ld, %ld cases; a case is slow after %ld s (EHL_STRESS_SLOW), "
       "hung after %ld s (EHL_STRESS_HANG)", seed, cases, slow_limit,
       hang_limit);
  for (long group = only < 0 ? 0 : only;
       only < 0 ? cnt->cases < cases : group == only; group++) {
    group_plan g;
    /* each group from its own seed, so that one can be replayed alone */
    rng_state = (uint64_t)seed ^ ((uint64_t)group * 0xd1b54a32d192ed03ULL);
    rng_next();
    random_options(&g);
    cnt->groups++;
    run_group_isolated(group, &g);
  }

  /* the tables */
  for (int sub = 0; sub < 2; sub++) {
    char line[512];
    int len = 0;
    len += snprintf(line + len, sizeof line - len, "%s verified/failed by "
                    "decade of Lambda:", sub ? "thin " : "thick");
    for (int d = 0; d < DECADES; d++)
      len += snprintf(line + len, sizeof line - len, " 1e%d:%ld/%ld", d - 6,
                      cnt->verified[sub][d], cnt->failed[sub][d]);
    diag("%s", line);
    len = snprintf(line, sizeof line, "%s failures by status:",
                   sub ? "thin " : "thick");
    for (int k = 0; k < NSTATUS; k++)
      if (cnt->by_status[sub][k])
        len += snprintf(line + len, sizeof line - len, " %d (%s): %ld", k - 5,
                        ehl_strerror(k - 5), cnt->by_status[sub][k]);
    diag("%s", line);
  }
  diag("uniform grid: verified %ld, clean failures %ld; clustered grid: "
       "verified %ld, clean failures %ld; clustered with a coarse contact "
       "(dense preconditioner): verified %ld, clean failures %ld; graded "
       "grid: verified %ld, clean failures %ld",
       cnt->by_grid[0][0], cnt->by_grid[0][1], cnt->by_grid[1][0],
       cnt->by_grid[1][1], cnt->by_grid[2][0], cnt->by_grid[2][1],
       cnt->by_grid[3][0], cnt->by_grid[3][1]);
  for (int op = 0; op < 4; op++)
    diag("%-24s verified %ld, clean failures %ld", op_name[op],
         cnt->by_op[op][0], cnt->by_op[op][1]);
  diag("%ld cases in %ld groups, %ld recoveries, %.1f s; wall per case: "
       "mean %.3f s, max %.3f s (%s)", cnt->cases, cnt->groups, cnt->recoveries,
       now_s() - t_start, cnt->cases ? cnt->sum_wall / cnt->cases : 0.0,
       cnt->max_wall, cnt->max_wall_case);
  diag("largest FFT-vs-direct film difference: %.3f of its round-off bound; "
       "largest recomputed residual: %.3f of rtol + round-off; most Newton "
       "steps in one call: %ld", cnt->max_film_rel, cnt->max_resid_ratio,
       cnt->worst_newton);
  diag("work budgets: %ld calls stopped by theirs; the largest share of its "
       "budget a call spent: %.3f", cnt->budget_stops, cnt->max_budget_share);
  if (cnt->cov_cases > 0) {
    long m = cnt->cov_values < 4096 ? cnt->cov_values : 4096;
    qsort(cnt->cov_ratio, (size_t)m, sizeof cnt->cov_ratio[0], cmp_double);
    diag("coverage (as t-coverage) over %ld ehl_compute results (%ld "
         "skipped: no 4n reference): the bars of c, A, B, E, h_min, h0 cover "
         "|q - q_ref| in %ld of %ld values (%.1f %%), worst |q - q_ref| / "
         "bars %.2f (%s), median bar / max(|q - q_ref|, ref bar) %.2f",
         cnt->cov_cases, cnt->cov_skipped, cnt->cov_covered, cnt->cov_values,
         100.0 * (double)cnt->cov_covered / (double)cnt->cov_values,
         cnt->cov_worst, cnt->cov_worst_case, cnt->cov_ratio[m / 2]);
  }

  ok(cnt->unverified == 0, "%ld 'converged' results failed the independent "
     "check (direct-sum film, residual, load, h > 0)", cnt->unverified);
  ok(cnt->dirty == 0, "%ld failures without a negative status, a message or "
     "converged = 0", cnt->dirty);
  ok(cnt->crashed == 0, "%ld groups crashed (signal or exit status)",
     cnt->crashed);
  ok(cnt->hung == 0, "%ld cases hung (no answer within EHL_STRESS_HANG = %ld s)",
     cnt->hung, hang_limit);
  ok(cnt->nonfinite_conv == 0, "%ld converged results with a NaN or inf in a "
     "reported field", cnt->nonfinite_conv);
  ok(cnt->nonfinite_fail == 0, "%ld failed results with a NaN or inf in a "
     "reported field (JSON would print null)", cnt->nonfinite_fail);
  ok(cnt->not_restored == 0, "%ld failed ehl_solve calls left the state "
     "changed (the header: the previous state is restored)", cnt->not_restored);
  ok(cnt->no_recovery == 0, "%ld of %ld solvers did not solve again at their "
     "last good Lambda after a failure", cnt->no_recovery, cnt->recoveries);
  ok(cnt->create_failed == 0, "%ld valid option sets refused by "
     "ehl_solver_create", cnt->create_failed);
  ok(cnt->wall_short == 0, "%ld results whose wall_s is not within [t/2 - 5 "
     "ms, t + 1 ms] of the call's measured time t", cnt->wall_short);
  ok(cnt->over_budget == 0, "%ld calls spent more convolutions than their "
     "max_convolutions (or reported a negative count)", cnt->over_budget);
  /* not an assertion: the bound on work is the budget's (deterministic);
   * wall time on a shared machine is only reported */
  diag("%ld cases slower than EHL_STRESS_SLOW = %ld s (slowest %.3f s)",
       cnt->slow, slow_limit, cnt->max_wall);
  return tap_done();
}
