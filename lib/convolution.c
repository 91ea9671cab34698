/* convolution.c -- the Toeplitz product delta = K p by a zero-padded FFT.
 *
 * The symmetric Toeplitz matrix K[|i-j|] (n x n) is embedded in a circulant
 * of length m >= 2n - 2 with first column
 *
 *     c = (K[0], K[1], ..., K[n-1], 0, ..., 0, K[n-1], ..., K[1]),
 *
 * so that (c * [p, 0]) restricted to 0..n-1 is K p: a lag d in
 * [-(n-1), n-1] taken mod m meets no other lag when m >= 2n - 1, and at
 * m = 2n - 2 only the lags +-(n-1) share a slot, which both need K[n-1]
 * (K is even).  So a grid of 2^k + 1 points transforms at length 2^(k+1).
 * c is real and even, so its DFT is real; we store only that real part,
 * times 1/m, and the product costs one r2c, m/2+1 real scalings, one c2r.
 *
 * Thread safety: the FFTW planner (and, by its manual, every FFTW routine
 * but fftw_execute*) must not run concurrently, so planning, destruction
 * and fftw_malloc/fftw_free are serialized on one static mutex.  Apply uses
 * only fftw_execute_dft_r2c/c2r on the object's own buffers, so distinct
 * objects may be applied from distinct threads.  FFTW calls made by the
 * application itself are outside this lock.  fftw_cleanup() is never
 * called: it would invalidate every plan in the process. */
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include <fftw3.h>

#include "ehl.h"
#include "ehl_kernel.h"

struct ehl_conv {
  size_t n;            /* points */
  size_t m;            /* FFT length, 5-smooth, >= 2n - 2 */
  double *K;           /* n influence coefficients */
  double *khat;        /* m/2 + 1: real DFT of the circulant, times 1/m */
  double *buf;         /* m reals (fftw_malloc) */
  fftw_complex *spec;  /* m/2 + 1 complex (fftw_malloc) */
  fftw_plan fwd;       /* r2c, buf -> spec */
  fftw_plan inv;       /* c2r, spec -> buf */
};

static pthread_mutex_t fftw_lock = PTHREAD_MUTEX_INITIALIZER;

static int is_smooth(size_t m)
{
  static const size_t primes[] = {2, 3, 5};
  size_t i;

  for (i = 0; i < 3; i++)
    while (m % primes[i] == 0)
      m /= primes[i];
  return m == 1;
}

/* Smallest 2^a 3^b 5^c >= target (target >= 1): FFTW's fastest sizes. */
static size_t fast_size(size_t target)
{
  size_t m = target;

  while (!is_smooth(m))
    m++;
  return m;
}

/* Buffers and plans, under the lock.  The planner may overwrite buf and
 * spec (FFTW_MEASURE), so they are filled only afterwards. */
static int plan_locked(ehl_conv *c, unsigned flags)
{
  const int m = (int)c->m;
  int status = EHL_SUCCESS;

  pthread_mutex_lock(&fftw_lock);
  c->buf = fftw_malloc(c->m * sizeof *c->buf);
  c->spec = fftw_malloc((c->m / 2 + 1) * sizeof *c->spec);
  if (!c->buf || !c->spec) {
    status = EHL_ENOMEM;
  } else {
    c->fwd = fftw_plan_dft_r2c_1d(m, c->buf, c->spec, flags);
    c->inv = fftw_plan_dft_c2r_1d(m, c->spec, c->buf, flags);
    if (!c->fwd || !c->inv)
      status = EHL_EEXTERNAL;
  }
  pthread_mutex_unlock(&fftw_lock);
  return status;
}

/* khat = DFT(c) / m; the imaginary part is round-off and is dropped. */
static void kernel_transform(ehl_conv *c)
{
  const size_t n = c->n, m = c->m, nspec = m / 2 + 1;
  const double inv_m = 1.0 / (double)m;
  size_t j;

  memset(c->buf, 0, m * sizeof *c->buf);
  c->buf[0] = c->K[0];
  for (j = 1; j < n; j++) {
    c->buf[j] = c->K[j];
    c->buf[m - j] = c->K[j];
  }
  fftw_execute_dft_r2c(c->fwd, c->buf, c->spec);
  for (j = 0; j < nspec; j++)
    c->khat[j] = c->spec[j][0] * inv_m;
}

static int half_space_influence(const void *data, size_t n, double dx,
                                double *K)
{
  (void)data;
  ehl_influence(n, dx, K);
  return EHL_SUCCESS;
}

int ehl_conv_create(size_t n, double dx, unsigned fftw_flags, ehl_conv **out)
{
  return ehl_conv_create_with(n, dx, fftw_flags, half_space_influence, NULL,
                              out);
}

int ehl_conv_create_with(size_t n, double dx, unsigned fftw_flags,
                         int (*influence)(const void *data, size_t n,
                                          double dx, double *K),
                         const void *data, ehl_conv **out)
{
  ehl_conv *c;
  int status;

  if (!out)
    return EHL_EINVAL;
  *out = NULL;
  /* FFTW's 1-d interface takes an int length. */
  if (n == 0 || n > (size_t)INT_MAX / 2 || !(dx > 0) || !isfinite(dx))
    return EHL_EINVAL;

  c = calloc(1, sizeof *c);
  if (!c)
    return EHL_ENOMEM;
  c->n = n;
  c->m = fast_size(n > 1 ? 2 * n - 2 : 1);
  if (c->m > (size_t)INT_MAX) {
    status = EHL_EINVAL;
    goto fail;
  }
  c->K = malloc(n * sizeof *c->K);
  c->khat = malloc((c->m / 2 + 1) * sizeof *c->khat);
  if (!c->K || !c->khat) {
    status = EHL_ENOMEM;
    goto fail;
  }
  status = plan_locked(c, fftw_flags);
  if (status != EHL_SUCCESS)
    goto fail;

  status = influence(data, n, dx, c->K);
  if (status != EHL_SUCCESS)
    goto fail;
  kernel_transform(c);
  *out = c;
  return EHL_SUCCESS;

fail:
  ehl_conv_free(c);
  return status;
}

void ehl_conv_apply(ehl_conv *c, const double *p, double *delta)
{
  const size_t n = c->n, m = c->m, nspec = m / 2 + 1;
  size_t q;

  /* p is read completely before delta is written: aliasing is safe. */
  memcpy(c->buf, p, n * sizeof *p);
  memset(c->buf + n, 0, (m - n) * sizeof *c->buf);
  fftw_execute_dft_r2c(c->fwd, c->buf, c->spec);
  for (q = 0; q < nspec; q++) {
    c->spec[q][0] *= c->khat[q];
    c->spec[q][1] *= c->khat[q];
  }
  fftw_execute_dft_c2r(c->inv, c->spec, c->buf);
  memcpy(delta, c->buf, n * sizeof *delta);
}

const double *ehl_conv_coefficients(const ehl_conv *c)
{
  return c->K;
}

void ehl_conv_free(ehl_conv *c)
{
  if (!c)
    return;
  pthread_mutex_lock(&fftw_lock);
  if (c->fwd)
    fftw_destroy_plan(c->fwd);
  if (c->inv)
    fftw_destroy_plan(c->inv);
  fftw_free(c->buf);
  fftw_free(c->spec);
  pthread_mutex_unlock(&fftw_lock);
  free(c->K);
  free(c->khat);
  free(c);
}

/* Plain double recursive summation, j ascending: error at most about
 * n eps sum_j |K p_j| (Higham's gamma_n bound), typically sqrt(n) eps.
 * Good enough as a reference for the FFT, whose error is O(eps log n);
 * the test checks both against a long double sum.  p and delta must not
 * overlap. */
void ehl_conv_direct(size_t n, const double *K, const double *p,
                     double *delta)
{
  size_t i, j;

  for (i = 0; i < n; i++) {
    double s = 0.0;
    for (j = 0; j <= i; j++)
      s += K[i - j] * p[j];
    for (j = i + 1; j < n; j++)
      s += K[j - i] * p[j];
    delta[i] = s;
  }
}
