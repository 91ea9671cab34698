/* bench-conv.c -- timing of the log-kernel deflection (not a test).
 *
 * For n = 2^lo .. 2^hi: ehl_conv_create (planning + coefficients + kernel
 * transform) and ehl_conv_apply with FFTW_ESTIMATE and FFTW_MEASURE side by
 * side, and the direct O(n^2) sum for n <= --direct-max, with the ratio
 * direct / FFT and the max difference FFT vs direct relative to max|delta|.
 *
 * Timing follows FFTW's libbench2/speed.c: the iteration count doubles
 * until the minimum over `repeats` runs exceeds time_min; min and median
 * per call are reported.  Create is timed once per n and flag: a second
 * FFTW_MEASURE create of the same size would hit the wisdom it made.
 *
 *   usage: bench-conv [--lo 8] [--hi 20] [--direct-max 16384]
 *                     [--time-min 0.05] [--repeats 5] */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <fftw3.h>

#include "ehl.h"
#include "ehl_kernel.h"

typedef struct {
  int lo, hi;           /* log2 n range */
  size_t direct_max;    /* largest n timed by the direct sum */
  double time_min;      /* seconds per measurement, at least */
  int repeats;          /* measurements per case */
} bench_opts;

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ------------------------------------------------------------------ */
/* Strict number parsing: the whole string, finite, in range. */

static int parse_long(const char *s, long lo, long hi, long *out)
{
  char *end;
  long v;
  errno = 0;
  v = strtol(s, &end, 10);
  if (errno || end == s || *end || v < lo || v > hi)
    return -1;
  *out = v;
  return 0;
}

static int parse_double(const char *s, double lo, double hi, double *out)
{
  char *end;
  double v;
  errno = 0;
  v = strtod(s, &end);
  if (errno || end == s || *end || !isfinite(v) || v < lo || v > hi)
    return -1;
  *out = v;
  return 0;
}

static void usage(FILE *f)
{
  fprintf(f, "usage: bench-conv [--lo L] [--hi H] [--direct-max N] "
             "[--time-min S] [--repeats R]\n"
             "  --lo L          smallest n = 2^L (default 8)\n"
             "  --hi H          largest n = 2^H (default 20, at most 26)\n"
             "  --direct-max N  direct sum only for n <= N (default 16384)\n"
             "  --time-min S    seconds per measurement (default 0.05)\n"
             "  --repeats R     measurements per case (default 5)\n");
}

static int parse_args(int argc, char **argv, bench_opts *o)
{
  static const struct option longopts[] = {
      {"lo", required_argument, NULL, 'l'},
      {"hi", required_argument, NULL, 'H'},
      {"direct-max", required_argument, NULL, 'd'},
      {"time-min", required_argument, NULL, 't'},
      {"repeats", required_argument, NULL, 'r'},
      {"help", no_argument, NULL, 'h'},
      {NULL, 0, NULL, 0}};
  long v;
  int c, idx = 0;

  o->lo = 8;
  o->hi = 20;
  o->direct_max = 16384;
  o->time_min = 0.05;
  o->repeats = 5;
  while ((c = getopt_long(argc, argv, "h", longopts, &idx)) != -1) {
    int bad = 0;
    switch (c) {
    case 'l': bad = parse_long(optarg, 0, 26, &v); o->lo = (int)v; break;
    case 'H': bad = parse_long(optarg, 0, 26, &v); o->hi = (int)v; break;
    case 'd':
      bad = parse_long(optarg, 0, 1L << 26, &v);
      o->direct_max = (size_t)v;
      break;
    case 't': bad = parse_double(optarg, 1e-6, 60, &o->time_min); break;
    case 'r': bad = parse_long(optarg, 1, 1000, &v); o->repeats = (int)v; break;
    case 'h': usage(stdout); exit(0);
    default: usage(stderr); exit(2);
    }
    if (bad) {
      fprintf(stderr, "bench-conv: invalid value '%s' for --%s\n", optarg,
              longopts[idx].name);
      exit(2);
    }
  }
  if (optind < argc || o->lo > o->hi) {
    usage(stderr);
    exit(2);
  }
  return 0;
}

/* ------------------------------------------------------------------ */
/* speed.c-style timer of one operation. */

typedef void (*op_fn)(void *ctx);

static int cmp_double(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Per-call min and median over `repeats` runs of `iters` calls, with iters
 * doubled until the fastest run takes at least time_min. */
static void time_op(op_fn op, void *ctx, const bench_opts *o, double *tmin,
                    double *tmed)
{
  double *t = malloc((size_t)o->repeats * sizeof *t);
  long iters = 1;

  if (!t) {
    *tmin = *tmed = NAN;
    return;
  }
  for (;;) {
    int r;
    for (r = 0; r < o->repeats; r++) {
      double t0 = now();
      long i;
      for (i = 0; i < iters; i++)
        op(ctx);
      t[r] = now() - t0;
    }
    qsort(t, (size_t)o->repeats, sizeof *t, cmp_double);
    if (t[0] >= o->time_min || iters > (1L << 40))
      break;
    iters *= 2;
  }
  *tmin = t[0] / (double)iters;
  *tmed = t[o->repeats / 2] / (double)iters;
  free(t);
}

struct apply_ctx {
  ehl_conv *c;
  const double *p;
  double *delta;
};

static void op_apply(void *v)
{
  struct apply_ctx *a = v;
  ehl_conv_apply(a->c, a->p, a->delta);
}

struct direct_ctx {
  size_t n;
  const double *K, *p;
  double *delta;
};

static void op_direct(void *v)
{
  struct direct_ctx *d = v;
  ehl_conv_direct(d->n, d->K, d->p, d->delta);
}

/* ------------------------------------------------------------------ */

static double max_rel_diff(size_t n, const double *a, const double *ref)
{
  double num = 0.0, den = 0.0;
  size_t i;
  for (i = 0; i < n; i++) {
    num = fmax(num, fabs(a[i] - ref[i]));
    den = fmax(den, fabs(ref[i]));
  }
  return den > 0 ? num / den : num;
}

/* xorshift64*: reproducible inputs in [0, 1) without a library. */
static double uniform(uint64_t *s)
{
  *s ^= *s >> 12;
  *s ^= *s << 25;
  *s ^= *s >> 27;
  return (double)((*s * 2685821657736338717ULL) >> 11) * 0x1.0p-53;
}

struct variant {
  double create_s, min_s, med_s, maxrel;
  double *delta;
};

/* Create (timed once), then time apply; returns 0 or an EHL status. */
static int run_variant(size_t n, double dx, unsigned flags, const double *p,
                       const bench_opts *o, struct variant *v)
{
  struct apply_ctx a;
  double t0 = now();
  int status = ehl_conv_create(n, dx, flags, &a.c);

  v->create_s = now() - t0;
  if (status)
    return status;
  a.p = p;
  a.delta = v->delta;
  time_op(op_apply, &a, o, &v->min_s, &v->med_s);
  ehl_conv_apply(a.c, p, v->delta);  /* the output compared below */
  ehl_conv_free(a.c);
  return 0;
}

static void print_header(const bench_opts *o)
{
  printf("# program = bench-conv\n");
  printf("# fftw = %s\n", fftw_version);
  printf("# clock = CLOCK_MONOTONIC\n");
  printf("# time_min = %g s per measurement (iterations doubled)\n",
         o->time_min);
  printf("# repeats = %d (min and median per call)\n", o->repeats);
  printf("# direct_max = %zu\n", o->direct_max);
  printf("# input = uniform [0,1) pressures, xorshift64* seed 2385, "
         "dx = 3/n\n");
  printf("# create = ehl_conv_create: FFTW planning + coefficients + "
         "kernel transform, timed once\n");
  printf("# ratio = direct min / FFT min; maxrel = max|fft - direct| / "
         "max|direct| (mostly the plain direct sum's own round-off)\n");
  printf("%8s %11s %11s %11s %11s %11s %11s %11s %11s %9s %9s %9s %9s\n",
         "n", "create_est", "fft_est", "fft_est_md", "create_mea",
         "fft_mea", "fft_mea_md", "direct", "direct_md", "ratio_est",
         "ratio_mea", "maxrel_est", "maxrel_mea");
}

static int bench_size(size_t n, const bench_opts *o)
{
  const double dx = 3.0 / (double)n;
  double *p = malloc(n * sizeof *p), *dir = malloc(n * sizeof *dir);
  struct variant est, mea;
  uint64_t seed = 2385;
  int status = EHL_ENOMEM;
  size_t i;

  est.delta = malloc(n * sizeof *est.delta);
  mea.delta = malloc(n * sizeof *mea.delta);
  if (!p || !dir || !est.delta || !mea.delta)
    goto done;
  for (i = 0; i < n; i++)
    p[i] = uniform(&seed);
  status = run_variant(n, dx, FFTW_ESTIMATE, p, o, &est);
  if (!status)
    status = run_variant(n, dx, FFTW_MEASURE, p, o, &mea);
  if (status)
    goto done;

  printf("%8zu %11.3e %11.3e %11.3e %11.3e %11.3e %11.3e", n, est.create_s,
         est.min_s, est.med_s, mea.create_s, mea.min_s, mea.med_s);
  if (n <= o->direct_max) {
    struct direct_ctx d;
    double dmin, dmed;
    double *K = malloc(n * sizeof *K);
    if (!K) {
      status = EHL_ENOMEM;
      goto done;
    }
    ehl_influence(n, dx, K);
    d.n = n;
    d.K = K;
    d.p = p;
    d.delta = dir;
    time_op(op_direct, &d, o, &dmin, &dmed);
    printf(" %11.3e %11.3e %9.1f %9.1f %9.2e %9.2e\n", dmin, dmed,
           dmin / est.min_s, dmin / mea.min_s,
           max_rel_diff(n, est.delta, dir), max_rel_diff(n, mea.delta, dir));
    free(K);
  } else {
    printf(" %11s %11s %9s %9s %9s %9.2e\n", "-", "-", "-", "-", "-",
           max_rel_diff(n, mea.delta, est.delta));
  }
  fflush(stdout);
done:
  free(p);
  free(dir);
  free(est.delta);
  free(mea.delta);
  return status;
}

int main(int argc, char **argv)
{
  bench_opts o;
  int k;

  parse_args(argc, argv, &o);
  print_header(&o);
  for (k = o.lo; k <= o.hi; k++) {
    int status = bench_size((size_t)1 << k, &o);
    if (status) {
      fprintf(stderr, "bench-conv: n = 2^%d failed with status %d\n", k,
              status);
      return 1;
    }
  }
  printf("# beyond direct_max, maxrel_mea is FFTW_MEASURE vs FFTW_ESTIMATE\n");
  return 0;
}
