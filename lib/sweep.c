/* sweep.c -- a list of Lambda solved by continuation, split into
 * contiguous segments that run on separate threads.
 *
 * Each segment owns one solver: it reaches its first Lambda by continuation
 * from the cold start, then each next one from the previous solution
 * (ehl_solve_continuation); ehl_parallel_map runs the segments.  Every
 * point is converged to rtol on the same grid and domain whichever segment
 * solves it, so a sweep on k threads
 * equals the serial one to solver tolerance.  The solvers are created
 * first, in the calling thread (FFTW planning is serialized anyway); the
 * threads only solve, each on its own solver. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "solver_impl.h"

typedef struct {
  ehl_solver *solver;
  const double *Lambda;
  size_t count;
  double T;
  ehl_result *results;
  int status; /* the first failed point's, or EHL_SUCCESS */
} segment;

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void run_segment(size_t k, void *arg)
{
  segment *g = (segment *)arg + k;
  g->status = EHL_SUCCESS;
  for (size_t i = 0; i < g->count; i++) {
    ehl_result *r = &g->results[i];
    double t0 = now_s();
    int rc = ehl_solve_continuation(g->solver, g->Lambda[i], g->T, r);
    if (rc != EHL_SUCCESS) {
      /* the solver keeps its last good state: the next point continues
       * from there */
      r->converged = 0;
      r->Lambda = g->Lambda[i];
      r->T = g->T;
      if (!r->message[0])
        snprintf(r->message, sizeof r->message, "%s", ehl_strerror(rc));
      if (g->status == EHL_SUCCESS)
        g->status = rc;
    }
    r->wall_s = now_s() - t0;
  }
}

int ehl_sweep(const ehl_options *opts, const double *Lambda, size_t count,
              double T, int threads, ehl_result *results)
{
  ehl_options o;
  segment seg[64];
  int rc = EHL_SUCCESS;
  size_t first = 0;
  double Lmax = 0.0;

  if (!opts || !Lambda || !results || count == 0 || threads < 1 ||
      !isfinite(T) || opts->tuning.n == 0)
    return EHL_EINVAL;
  for (size_t i = 0; i < count; i++) {
    if (!(Lambda[i] > 0) || !isfinite(Lambda[i]))
      return EHL_EINVAL;
    Lmax = fmax(Lmax, Lambda[i]);
  }
  o = *opts;
  /* one domain for every segment (the serial sweep's: that of the largest
   * Lambda), else the segments would solve different discrete problems */
  if (o.problem.x_min == 0 && o.problem.x_max == 0) {
    o.problem.x_max = ehl_domain_halfwidth(&o, Lmax);
    o.problem.x_min = -o.problem.x_max;
  }
  if ((size_t)threads > count)
    threads = (int)count;
  if (threads > 64)
    threads = 64;
  /* contiguous segments of near-equal length; the solvers are made here,
   * before any thread starts, so a bad option changes nothing */
  for (int k = 0; k < threads; k++) {
    size_t len = count / (size_t)threads + ((size_t)k < count % (size_t)threads);
    seg[k] = (segment){NULL, Lambda + first, len, T, results + first, 0};
    first += len;
    if (rc == EHL_SUCCESS)
      rc = ehl_solver_create(&o, Lambda[first - len], &seg[k].solver);
  }
  if (rc != EHL_SUCCESS) {
    for (int k = 0; k < threads; k++)
      ehl_solver_free(seg[k].solver);
    return rc;
  }
  /* one segment per thread (without threads: all here, serially) */
  ehl_parallel_map((size_t)threads, threads, run_segment, NULL, seg);
  for (int k = 0; k < threads; k++) {
    if (rc == EHL_SUCCESS)
      rc = seg[k].status;
    ehl_solver_free(seg[k].solver);
  }
  return rc;
}
