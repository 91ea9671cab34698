/* t-convolution.c -- the log-kernel deflection (lib/influence.c,
 * lib/convolution.c) against references that do not share its code:
 * GSL quadrature of the hat-function integral, a compensated direct sum,
 * Toeplitz identities, and the Hertz closed form with an asymptotic error
 * model derived below. */
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include <fftw3.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_rng.h>

#include "ehl.h"
#include "ehl_kernel.h"
#include "tap.h"

#define EPS DBL_EPSILON

static const double TWO_OVER_PI = 0.63661977236758134307553505349006;
static const double LN2 = 0.69314718055994530941723212145818;
static const double ZETA_M_HALF = -0.20788622497735456602; /* zeta(-1/2) */

static double *xmalloc(size_t n)
{
  double *a = malloc((n ? n : 1) * sizeof *a);
  if (!a) {
    fprintf(stderr, "t-convolution: out of memory\n");
    exit(99);
  }
  return a;
}

static double max_abs(size_t n, const double *a)
{
  double m = 0.0;
  size_t i;
  for (i = 0; i < n; i++)
    m = fmax(m, fabs(a[i]));
  return m;
}

static double max_abs_diff(size_t n, const double *a, const double *b)
{
  double m = 0.0;
  size_t i;
  for (i = 0; i < n; i++)
    m = fmax(m, fabs(a[i] - b[i]));
  return m;
}

static double log2_len(size_t m)
{
  return fmax(1.0, log2((double)m));
}

/* Round-off floor of one FFT apply: 50 eps log2(m) (Higham's FFT bound,
 * O(eps log m), with room for its constant, the kernel transform and the
 * two transforms). */
static double fft_floor(size_t n)
{
  return 50.0 * EPS * log2_len(2 * n);
}

/* ---------------------------------------------------------------------
 * Influence coefficients vs GSL quadrature of
 *     b(k) = Int_{-1}^{1} ln|k - u| (1 - |u|) du,
 * split at the kink u = 0.
 * k >= 2: b = ln k + Int log1p(-u/k) (1 - |u|) du (the hat has unit mass,
 *   so the small remainder keeps full relative accuracy), by 20-point
 *   Gauss-Legendre on each half: the integrand is analytic with its
 *   singularity at u = k, which maps to t >= 3 on the half mapped to
 *   [-1, 1], so the error is below rho^-40 with rho = 3 + sqrt 8:
 *   1e-31, i.e. exact to round-off.
 * k = 0, 1: the log singularity sits at an endpoint (u = 0, resp. u = 1):
 *   QAWS, whose weight log(u - a) or log(b - u) takes it exactly, times the
 *   linear factor 1 -+ u (integrated exactly by its Clenshaw-Curtis rule);
 *   the smooth half of k = 1 by Gauss-Legendre as above. */

struct bparam {
  double k;
  double side;   /* hat factor 1 + side u: +1 on [-1, 0], -1 on [0, 1] */
};

static double b_smooth(double u, void *v)
{
  const struct bparam *bp = v;
  return log1p(-u / bp->k) * (1.0 + bp->side * u);
}

static double b_linear(double u, void *v)
{
  const struct bparam *bp = v;
  return 1.0 + bp->side * u;
}

/* Int_a^b f(u) log(u - a) (mu = 1) or log(b - u) (nu = 1). */
static double qaws_log(gsl_function *F, double a, double b, int mu, int nu)
{
  gsl_integration_qaws_table *t =
      gsl_integration_qaws_table_alloc(0.0, 0.0, mu, nu);
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(100);
  double res = NAN, err;
  int status = gsl_integration_qaws(F, a, b, t, 0.0, 1e-13, 100, w, &res,
                                    &err);

  if (status)
    diag("qaws on [%g, %g]: GSL status %d (%s)", a, b, status,
         gsl_strerror(status));
  gsl_integration_workspace_free(w);
  gsl_integration_qaws_table_free(t);
  return res;
}

static double b_quadrature(double k)
{
  gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(20);
  struct bparam left = {k, 1.0}, right = {k, -1.0};
  gsl_function L, R;
  double b;

  L.params = &left;
  R.params = &right;
  if (k == 0.0) {         /* ln|u| = log(0 - u) on the left, log(u) right */
    L.function = R.function = b_linear;
    b = qaws_log(&L, -1.0, 0.0, 0, 1) + qaws_log(&R, 0.0, 1.0, 1, 0);
  } else if (k == 1.0) {  /* log1p(-u) = log(1 - u): singular at u = 1 */
    L.function = b_smooth;
    R.function = b_linear;
    b = gsl_integration_glfixed(&L, -1.0, 0.0, gl) +
        qaws_log(&R, 0.0, 1.0, 0, 1);
  } else {
    L.function = R.function = b_smooth;
    b = log(k) + gsl_integration_glfixed(&L, -1.0, 0.0, gl) +
        gsl_integration_glfixed(&R, 0.0, 1.0, gl);
  }
  gsl_integration_glfixed_table_free(gl);
  return b;
}

/* Scale of the bracket: the spec is 1e-15 relative to ln k (1 for k < 3). */
static double b_scale(double k)
{
  return fmax(1.0, k > 0 ? log(k) : 0.0);
}

static void test_influence_quadrature(void)
{
  static const double large[] = {1000, 123457, 2097151};
  const size_t nk = 2097152;
  double *K = xmalloc(nk);
  double b_lib[41], b_ref[41];
  size_t k, i;

  /* dx = 1: K = (2/pi) b exactly up to the final rounding. */
  ehl_influence(nk, 1.0, K);
  for (k = 0; k <= 40; k++) {
    b_ref[k] = b_quadrature((double)k);
    b_lib[k] = K[k] / TWO_OVER_PI;
    is_abs(b_lib[k], b_ref[k], 8 * EPS * b_scale(k),
           "influence b(%zu) %s vs GSL %s: tol 8 eps max(1,ln k) (spec "
           "1e-15 ln k + roundings of K <-> b and of the quadrature)", k,
           k < 5 ? "closed form" : "series", k < 2 ? "qaws" : "glfixed");
  }
  for (i = 0; i < sizeof large / sizeof large[0]; i++) {
    double ref = b_quadrature(large[i]);
    is_abs(K[(size_t)large[i]] / TWO_OVER_PI, ref, 8 * EPS * b_scale(large[i]),
           "influence b(%.0f) series vs GSL glfixed: tol 8 eps ln k",
           large[i]);
  }
  /* The switch closed form (k < 5) -> series (k >= 5): the step across it
   * must be the true step, to the same tolerance. */
  is_abs(b_lib[5] - b_lib[4], b_ref[5] - b_ref[4], 16 * EPS * b_scale(5),
         "switch continuity b(5)-b(4) vs quadrature: tol 2 x 8 eps ln 5");
  free(K);
}

/* Assembly with dx != 1: K = (2/pi) dx (ln dx + b), compared relative to
 * the size of its summands (K itself crosses zero near k dx = 1). */
static void test_influence_dx(void)
{
  const size_t n = 4801;
  const double dx = 3.0 / (n - 1);
  static const size_t ks[] = {0, 1, 2, 4, 5, 6, 40, 1000, 1600, 4800};
  double *K = xmalloc(n);
  size_t i;

  ehl_influence(n, dx, K);
  for (i = 0; i < sizeof ks / sizeof ks[0]; i++) {
    double b = b_quadrature((double)ks[i]);
    double want = TWO_OVER_PI * dx * (log(dx) + b);
    double scale = TWO_OVER_PI * dx * (fabs(log(dx)) + fabs(b));
    is_abs(K[ks[i]], want, 8 * EPS * scale,
           "K[%zu] dx=3/4800 vs (2/pi) dx (ln dx + GSL b): tol 8 eps "
           "(2/pi) dx (|ln dx| + |b|)", ks[i]);
  }
  free(K);
}

/* ---------------------------------------------------------------------
 * FFT vs direct sums. The reference is a compensated dot product (Dot2 of
 * Ogita, Rump & Oishi: TwoSum + TwoProduct by fma), as accurate as a sum
 * in twice the working precision, so the library's plain direct sum can be
 * checked against it too. */

static void ref_direct(size_t n, const double *K, const double *p,
                       double *delta)
{
  size_t i, j;

  for (i = 0; i < n; i++) {
    double s = 0.0, c = 0.0;
    for (j = 0; j < n; j++) {
      const double a = K[i > j ? i - j : j - i];
      const double prod = a * p[j];
      const double perr = fma(a, p[j], -prod);
      const double t = s + prod;
      const double z = t - s;
      c += (s - (t - z)) + (prod - z) + perr;
      s = t;
    }
    delta[i] = s + c;
  }
}

/* max_i sum_j |K_ij p_j|: the scale of every rounding error in K p. */
static double abs_scale(size_t n, const double *K, const double *p)
{
  double m = 0.0;
  size_t i, j;

  for (i = 0; i < n; i++) {
    double s = 0.0;
    for (j = 0; j < n; j++)
      s += fabs(K[i > j ? i - j : j - i] * p[j]);
    m = fmax(m, s);
  }
  return m;
}

static void random_fill(gsl_rng *r, size_t n, double *p)
{
  size_t j;
  for (j = 0; j < n; j++)
    p[j] = gsl_rng_uniform(r);
}

static void test_fft_vs_direct(void)
{
  static const size_t ns[] = {1, 2, 3, 17, 100, 1000, 4096, 5000};
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  size_t t;

  gsl_rng_set(r, 2385);
  for (t = 0; t < sizeof ns / sizeof ns[0]; t++) {
    const size_t n = ns[t];
    double *p = xmalloc(n), *fft = xmalloc(n), *dir = xmalloc(n);
    double *ref = xmalloc(n);
    ehl_conv *c;
    double S, dmax;
    int status;

    random_fill(r, n, p);
    status = ehl_conv_create(n, 3.0 / n, FFTW_ESTIMATE, &c);
    ok(status == EHL_SUCCESS, "ehl_conv_create n=%zu returns 0 (got %d)", n,
       status);
    if (status != EHL_SUCCESS)
      break;
    ehl_conv_apply(c, p, fft);
    ehl_conv_direct(n, ehl_conv_coefficients(c), p, dir);
    ref_direct(n, ehl_conv_coefficients(c), p, ref);
    S = abs_scale(n, ehl_conv_coefficients(c), p);
    dmax = max_abs(n, ref);
    diag("n=%zu: max|delta| = %.4g, max sum|K p| = %.4g", n, dmax, S);
    ok(max_abs_diff(n, fft, ref) <= fft_floor(n) * dmax,
       "FFT vs compensated direct n=%zu: max err %.2e = %.2f eps max|delta| "
       "<= 50 eps log2(2n) max|delta| (FFT round-off)",
       n, max_abs_diff(n, fft, ref), max_abs_diff(n, fft, ref) / (EPS * dmax));
    ok(max_abs_diff(n, dir, ref) <= (n + 1) * EPS * S,
       "ehl_conv_direct vs compensated n=%zu: max err %.2e = %.2f eps S "
       "<= (n+1) eps S, S = max sum|K p| (Higham's bound)",
       n, max_abs_diff(n, dir, ref), max_abs_diff(n, dir, ref) / (EPS * S));
    ehl_conv_free(c);
    free(p);
    free(fft);
    free(dir);
    free(ref);
  }
  gsl_rng_free(r);
}

/* FFTW_MEASURE picks other codelets: same answer to round-off. */
static void test_measure(void)
{
  const size_t n = 1000;
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  double *p = xmalloc(n), *a = xmalloc(n), *b = xmalloc(n);
  ehl_conv *ce, *cm;

  gsl_rng_set(r, 31);
  if (ok(ehl_conv_create(n, 0.01, FFTW_ESTIMATE, &ce) == 0 &&
             ehl_conv_create(n, 0.01, FFTW_MEASURE, &cm) == 0,
         "create n=%zu with FFTW_ESTIMATE and FFTW_MEASURE", n)) {
    random_fill(r, n, p); /* after planning: MEASURE may scribble */
    ehl_conv_apply(ce, p, a);
    ehl_conv_apply(cm, p, b);
    ok(max_abs_diff(n, a, b) <= 2 * fft_floor(n) * max_abs(n, a),
       "FFTW_MEASURE vs FFTW_ESTIMATE n=%zu: max diff %.2e <= 2 x 50 eps "
       "log2(2n) max|delta| (two FFT round-offs)",
       n, max_abs_diff(n, a, b));
    ehl_conv_free(ce);
    ehl_conv_free(cm);
  }
  free(p);
  free(a);
  free(b);
  gsl_rng_free(r);
}

/* ---------------------------------------------------------------------
 * Identities of a symmetric Toeplitz operator (FFTW verify-lib style). */

static void test_identities(void)
{
  const size_t n = 600, lo = 50, hi = 400;
  const double alpha = 2.385, beta = -0.713;
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  double *p = xmalloc(n), *q = xmalloc(n), *s = xmalloc(n);
  double *dp = xmalloc(n), *dq = xmalloc(n), *ds = xmalloc(n);
  double *comb = xmalloc(n);
  const double *K;
  double tol, err;
  ehl_conv *c;
  size_t i;

  gsl_rng_set(r, 7);
  if (!ok(ehl_conv_create(n, 0.005, FFTW_ESTIMATE, &c) == 0,
          "create n=%zu for the identities", n))
    goto done;
  K = ehl_conv_coefficients(c);

  /* Impulse at node j: column j of the Toeplitz matrix. */
  memset(p, 0, n * sizeof *p);
  p[lo] = 1.0;
  ehl_conv_apply(c, p, dp);
  err = 0.0;
  for (i = 0; i < n; i++)
    err = fmax(err, fabs(dp[i] - K[i > lo ? i - lo : lo - i]));
  ok(err <= fft_floor(n) * max_abs(n, K),
     "impulse at %zu gives K[|i-%zu|]: max err %.2e <= 50 eps log2(2n) "
     "max|K|", lo, lo, err);

  /* Shift: p supported on [lo, hi), shifted by one node. */
  memset(p, 0, n * sizeof *p);
  memset(s, 0, n * sizeof *s);
  for (i = lo; i < hi; i++) {
    p[i] = gsl_rng_uniform(r);
    s[i + 1] = p[i];
  }
  ehl_conv_apply(c, p, dp);
  ehl_conv_apply(c, s, ds);
  tol = 2 * fft_floor(n) * max_abs(n, dp);
  ok(max_abs_diff(n - 1, ds + 1, dp) <= tol,
     "shift: delta(p shifted by 1)[i+1] = delta(p)[i]: max err %.2e <= "
     "2 x 50 eps log2(2n) max|delta| (two applies)",
     max_abs_diff(n - 1, ds + 1, dp));

  /* Reversal: K is symmetric, so reversing p reverses delta. */
  random_fill(r, n, p);
  for (i = 0; i < n; i++)
    s[i] = p[n - 1 - i];
  ehl_conv_apply(c, p, dp);
  ehl_conv_apply(c, s, ds);
  err = 0.0;
  for (i = 0; i < n; i++)
    err = fmax(err, fabs(ds[i] - dp[n - 1 - i]));
  ok(err <= 2 * fft_floor(n) * max_abs(n, dp),
     "reversal: delta(reverse p) = reverse delta(p): max err %.2e <= "
     "2 x 50 eps log2(2n) max|delta|", err);

  /* Linearity with high-entropy coefficients. */
  random_fill(r, n, q);
  for (i = 0; i < n; i++)
    s[i] = alpha * p[i] + beta * q[i];
  ehl_conv_apply(c, q, dq);
  ehl_conv_apply(c, s, ds);
  for (i = 0; i < n; i++)
    comb[i] = alpha * dp[i] + beta * dq[i];
  tol = 3 * fft_floor(n) *
        (fabs(alpha) * max_abs(n, dp) + fabs(beta) * max_abs(n, dq));
  ok(max_abs_diff(n, ds, comb) <= tol,
     "linearity: delta(%.3f p %+.3f q) = combination: max err %.2e <= "
     "3 x 50 eps log2(2n) (|a| max|dp| + |b| max|dq|)",
     alpha, beta, max_abs_diff(n, ds, comb));

  ehl_conv_free(c);
done:
  free(p);
  free(q);
  free(s);
  free(dp);
  free(dq);
  free(ds);
  free(comb);
  gsl_rng_free(r);
}

/* p and delta the same array: bit-identical to separate arrays (the same
 * plan runs on the same internal buffers either way). */
static void test_alias(void)
{
  const size_t n = 777;
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  double *p = xmalloc(n), *d = xmalloc(n);
  ehl_conv *c;

  gsl_rng_set(r, 11);
  random_fill(r, n, p);
  if (ok(ehl_conv_create(n, 0.01, FFTW_ESTIMATE, &c) == 0,
         "create n=%zu for aliasing", n)) {
    ehl_conv_apply(c, p, d);
    ehl_conv_apply(c, p, p);
    ok(memcmp(p, d, n * sizeof *p) == 0,
       "apply(c, p, p) is bit-identical to apply(c, p, d) (p, delta alias)");
    ehl_conv_free(c);
  }
  free(p);
  free(d);
  gsl_rng_free(r);
}

/* ---------------------------------------------------------------------
 * Distinct objects in distinct threads: create, apply, free concurrently
 * (exercises the planner lock) and compare with a serial result. */

struct job {
  size_t n;
  const double *p;
  const double *want;
  double err;
  int status;
};

static void *run_job(void *v)
{
  struct job *jb = v;
  double *d = xmalloc(jb->n);
  int rep;

  jb->err = 0.0;
  jb->status = 0;
  for (rep = 0; rep < 20; rep++) {
    ehl_conv *c;
    int s = ehl_conv_create(jb->n, 0.01, FFTW_ESTIMATE, &c);
    if (s) {
      jb->status = s;
      break;
    }
    ehl_conv_apply(c, jb->p, d);
    jb->err = fmax(jb->err, max_abs_diff(jb->n, d, jb->want));
    ehl_conv_free(c);
  }
  free(d);
  return NULL;
}

static void test_threads(void)
{
  enum { NT = 4 };
  const size_t n = 1500;
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  double *p = xmalloc(n), *want = xmalloc(n);
  pthread_t th[NT];
  int started[NT] = {0};
  struct job jobs[NT];
  ehl_conv *c;
  double err = 0.0;
  int t, status = 0;

  gsl_rng_set(r, 13);
  random_fill(r, n, p);
  if (ehl_conv_create(n, 0.01, FFTW_ESTIMATE, &c) != 0)
    status = -1;
  else {
    ehl_conv_apply(c, p, want);
    ehl_conv_free(c);
  }
  for (t = 0; t < NT; t++) {
    jobs[t].n = n;
    jobs[t].p = p;
    jobs[t].want = want;
    if (pthread_create(&th[t], NULL, run_job, &jobs[t]) != 0)
      run_job(&jobs[t]);   /* no thread: still check the result */
    else
      started[t] = 1;
  }
  for (t = 0; t < NT; t++) {
    if (started[t])
      pthread_join(th[t], NULL);
    err = fmax(err, jobs[t].err);
    if (jobs[t].status)
      status = jobs[t].status;
  }
  ok(status == 0 && err <= fft_floor(n) * max_abs(n, want),
     "%d threads x 20 create/apply/free n=%zu vs serial: status %d, max "
     "diff %.2e <= 50 eps log2(2n) max|delta|", NT, n, status, err);
  free(p);
  free(want);
  gsl_rng_free(r);
}

/* ---------------------------------------------------------------------
 * Hertz: p = sqrt(1 - x^2) at the nodes of [-1.5, 1.5] (nodes at +-1),
 * exact deflection x^2 - 1/2 - ln 2 on |x| <= 1.
 *
 * Error model.  The hat integration is exact, so the whole error is that
 * of the piecewise-linear interpolant of p.  Near x = 1, p ~ sqrt(2 t h)
 * with 1 - s = t h, and the interpolation error is sqrt(2h) E(t),
 * E = (linear interpolant of sqrt at the integers) - sqrt <= 0.  Hence
 * for the deflection error at x:
 *   far from the edges:  (2/pi) sqrt2 zeta(-1/2) h^1.5 ln|1 - x^2| + O(h^2)
 *                        (Int E = zeta(-1/2), Euler-Maclaurin), so at
 *                        x = 0 the h^1.5 term vanishes: order 2 there;
 *   at x = +-1:          (2/pi) sqrt2 h^1.5 (zeta(-1/2) ln(2h) + I1)
 *                        + O(h^2),  I1 = Int_0^inf ln t E(t) dt,
 * which is the maximum on |x| <= 1: order 1.5 up to the log factor, i.e.
 * the observed order between h and h/2 is log2(lead(h)/lead(h/2)),
 * 1.29 .. 1.36 on these grids, tending to 1.5 only like 1.5 - 1/|ln h|. */

struct cellp {
  double k;
};

/* ln t E(t) on [k, k+1], E written without cancellation. */
static double lnE(double t, void *v)
{
  const double k = ((const struct cellp *)v)->k;
  const double a = sqrt(k), b = sqrt(k + 1), r = sqrt(t);
  if (t <= 0.0)
    return 0.0;
  return -log(t) * (t - k) * (k + 1 - t) / ((a + b) * (r + a) * (r + b));
}

/* I1 by cells 0..N-1 plus the tail, where E averages -t^-1.5 / 48:
 * Int_N^inf -ln t t^-1.5 / 48 dt = -(2 ln N + 4) / (48 sqrt N).  The
 * result moves by 2e-9 from N = 256 to N = 65536. */
static double hertz_I1(void)
{
  const int N = 256;
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  double sum = 0.0;
  int k;

  for (k = 0; k < N; k++) {
    struct cellp cp;
    gsl_function F;
    double res, err;
    cp.k = k;
    F.function = lnE;
    F.params = &cp;
    gsl_integration_qags(&F, k, k + 1, 0.0, 1e-13, 200, w, &res, &err);
    sum += res;
  }
  gsl_integration_workspace_free(w);
  return sum - (2 * log((double)N) + 4) / (48 * sqrt((double)N));
}

static double hertz_lead(double h, double I1)
{
  return TWO_OVER_PI * sqrt(2.0) * pow(h, 1.5) * (ZETA_M_HALF * log(2 * h) + I1);
}

/* Max error on |x| <= 1 (and where), and the error at x = 0. */
static int hertz_errors(size_t n, double *emax, double *xmax, double *e0)
{
  double *p = xmalloc(n), *d = xmalloc(n), *x = xmalloc(n);
  ehl_conv *c;
  size_t j;
  int status;

  for (j = 0; j < n; j++) {
    /* integer times 1.5 is exact: the nodes at +-1 and 0 are exact */
    x[j] = 1.5 * (2.0 * j - (double)(n - 1)) / (double)(n - 1);
    p[j] = fabs(x[j]) < 1 ? sqrt((1 - x[j]) * (1 + x[j])) : 0.0;
  }
  status = ehl_conv_create(n, 3.0 / (n - 1), FFTW_ESTIMATE, &c);
  if (status == EHL_SUCCESS) {
    ehl_conv_apply(c, p, d);
    *emax = 0.0;
    for (j = 0; j < n; j++) {
      double e;
      if (fabs(x[j]) > 1)
        continue;
      e = d[j] - (x[j] * x[j] - 0.5 - LN2);
      if (fabs(e) > *emax) {
        *emax = fabs(e);
        *xmax = x[j];
      }
      if (x[j] == 0.0)
        *e0 = e;
    }
    ehl_conv_free(c);
  }
  free(p);
  free(d);
  free(x);
  return status;
}

static void test_hertz(void)
{
  enum { NG = 5 };
  static const size_t ns[NG] = {301, 601, 1201, 2401, 4801};
  double h[NG], emax[NG], xmax[NG], e0[NG], lead[NG];
  const double I1 = hertz_I1();
  int g;

  diag("Hertz error model: I1 = %.10f, zeta(-1/2) = %.10f", I1, ZETA_M_HALF);
  for (g = 0; g < NG; g++) {
    h[g] = 3.0 / (ns[g] - 1);
    if (hertz_errors(ns[g], &emax[g], &xmax[g], &e0[g]) != EHL_SUCCESS) {
      ok(0, "Hertz n=%zu: ehl_conv_create failed", ns[g]);
      return;
    }
    lead[g] = hertz_lead(h[g], I1);
    diag("Hertz n=%5zu h=%.4e: max err %.4e at x=%+.0f, model %.4e "
         "(ratio %.4f), err(0) %.3e = %.4f h^2",
         ns[g], h[g], emax[g], xmax[g], lead[g], emax[g] / lead[g], e0[g],
         e0[g] / (h[g] * h[g]));
  }
  /* Next term O(h^2) (the smooth-part error, cf. err(0) ~ 0.17 h^2):
   * relative to the lead <= 0.2 h^0.5 / 0.83, 2.4% at h = 0.01, so it moves
   * the order by < 0.01 and the finest error by < 1%. */
  for (g = 0; g + 1 < NG; g++) {
    double obs = log2(emax[g] / emax[g + 1]);
    double model = log2(lead[g] / lead[g + 1]);
    is_abs(obs, model, 0.05,
           "Hertz max-norm order n=%zu->%zu vs model log2(lead(h)/lead(h/2)) "
           "(-> 1.5 with log factor): tol 0.05 (O(h^0.5) rel. correction "
           "moves it < 0.01)", ns[g], ns[g + 1]);
  }
  for (g = 0; g + 1 < NG; g++)
    is_abs(log2(fabs(e0[g] / e0[g + 1])), 2.0, 0.1,
           "Hertz order at x=0 n=%zu->%zu vs 2 (h^1.5 term ~ ln|1-x^2| = 0): "
           "tol 0.1", ns[g], ns[g + 1]);
  ok(fabs(xmax[NG - 1]) == 1.0,
     "Hertz max error on |x|<=1 sits at the edge x=%+.0f (model: at +-1)",
     xmax[NG - 1]);
  is_rel(emax[NG - 1], lead[NG - 1], 0.05,
         "Hertz finest (n=%zu) max err vs model (2/pi) sqrt2 h^1.5 "
         "(zeta(-1/2) ln 2h + I1): tol 5%% (O(h^0.5) term < 1%%)",
         ns[NG - 1]);
}

/* ---------------------------------------------------------------------
 * Error returns: bad calls give EHL_EINVAL and *out = NULL; a NULL plan
 * (FFTW_WISDOM_ONLY without wisdom) gives EHL_EEXTERNAL; afterwards the
 * same size plans and applies normally.  EHL_ENOMEM is not provoked. */

static void test_errors(void)
{
  static int dummy;
  ehl_conv *c = (ehl_conv *)(void *)&dummy;  /* non-NULL: must be reset */
  double p[3] = {1, 2, 3}, d[3], ref[3];
  int s;

  s = ehl_conv_create(0, 1.0, FFTW_ESTIMATE, &c);
  ok(s == EHL_EINVAL && c == NULL, "n=0 -> EHL_EINVAL, *out=NULL (got %d)",
     s);
  s = ehl_conv_create(3, 0.0, FFTW_ESTIMATE, &c);
  ok(s == EHL_EINVAL && c == NULL, "dx=0 -> EHL_EINVAL (got %d)", s);
  s = ehl_conv_create(3, -1.0, FFTW_ESTIMATE, &c);
  ok(s == EHL_EINVAL, "dx<0 -> EHL_EINVAL (got %d)", s);
  s = ehl_conv_create(3, NAN, FFTW_ESTIMATE, &c);
  ok(s == EHL_EINVAL, "dx=NaN -> EHL_EINVAL (got %d)", s);
  s = ehl_conv_create(3, INFINITY, FFTW_ESTIMATE, &c);
  ok(s == EHL_EINVAL, "dx=inf -> EHL_EINVAL (got %d)", s);
  s = ehl_conv_create((size_t)-1 / 2, 1.0, FFTW_ESTIMATE, &c);
  ok(s == EHL_EINVAL, "n beyond FFTW's int lengths -> EHL_EINVAL (got %d)",
     s);
  ok(ehl_conv_create(3, 1.0, FFTW_ESTIMATE, NULL) == EHL_EINVAL,
     "out=NULL -> EHL_EINVAL");

  /* No plan for length 2n-1 = 5 exists yet in this process. */
  s = ehl_conv_create(3, 1.0, FFTW_WISDOM_ONLY, &c);
  ok(s == EHL_EEXTERNAL && c == NULL,
     "FFTW_WISDOM_ONLY without wisdom -> NULL plan -> EHL_EEXTERNAL (got %d)",
     s);
  s = ehl_conv_create(3, 1.0, FFTW_ESTIMATE, &c);
  if (ok(s == EHL_SUCCESS, "after the failure the same size plans (got %d)",
         s)) {
    ehl_conv_apply(c, p, d);
    ref_direct(3, ehl_conv_coefficients(c), p, ref);
    ok(max_abs_diff(3, d, ref) <= fft_floor(3) * max_abs(3, ref),
       "... and applies correctly: max err %.2e", max_abs_diff(3, d, ref));
    ehl_conv_free(c);
  }
  ehl_conv_free(NULL);
  ok(1, "ehl_conv_free(NULL) is a no-op");
}

int main(void)
{
  gsl_set_error_handler_off();
  test_errors();   /* first: it needs a size never planned before */
  test_influence_quadrature();
  test_influence_dx();
  test_fft_vs_direct();
  test_measure();
  test_identities();
  test_alias();
  test_threads();
  test_hertz();
  return tap_done();
}
