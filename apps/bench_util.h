/* bench_util.h -- what ehl-bench needs besides the solver: a clock,
 * FFTW-speed.c style repeats (min and median), a log-log power-law fit, a
 * measurement in a forked child (its own peak memory, a time limit), and
 * the machine description. */
#ifndef EHL_BENCH_UTIL_H
#define EHL_BENCH_UTIL_H

#include <stddef.h>

double bench_now(void);

/* Timing samples: add one, then read min and median. */
#define BENCH_MAX_SAMPLES 64
typedef struct {
  double t[BENCH_MAX_SAMPLES];
  int count;
} bench_samples;
void bench_add(bench_samples *b, double t);
double bench_min(const bench_samples *b);
double bench_median(const bench_samples *b);

/* Repeat fn until at least min_reps runs and min_total seconds (at most
 * BENCH_MAX_SAMPLES runs); each run is timed alone. */
void bench_repeat(void (*fn)(void *), void *arg, int min_reps,
                  double min_total, bench_samples *out);

/* y = C x^k by least squares on (ln x, ln y) (gsl_fit_linear) over the m
 * points with x, y > 0; returns the number of points used (k, C are NAN
 * below 2). */
int bench_fit_power(size_t m, const double *x, const double *y, double *k,
                    double *C);

/* Run fn(arg, out) in a forked child with a limit of limit_s seconds; the
 * child's out (size bytes) comes back through a pipe.  *peak_kb and
 * *base_kb get the child's peak resident set (getrusage RUSAGE_SELF
 * ru_maxrss) at its end and at its start.  Returns 0, or -1 if the child
 * failed or ran out of time (*timed_out says which). */
int bench_in_child(void (*fn)(void *arg, void *out), void *arg, void *out,
                   size_t size, unsigned limit_s, long *peak_kb,
                   long *base_kb, int *timed_out);

/* Machine: online processors, CPU model from /proc/cpuinfo, load, local
 * date, OPENBLAS_NUM_THREADS. */
typedef struct {
  long nproc;
  char cpu[128];
  char date[64];
  char openblas_threads[64];
  char loadavg[64];   /* /proc/loadavg: 1, 5, 15 minutes */
} bench_machine;
void bench_machine_get(bench_machine *m);

#endif /* EHL_BENCH_UTIL_H */
