/* t-threads.c -- two solver objects used from two threads at once give
 * bit-identical results to the same solves done serially (issue 7).
 *
 * A job creates its own solver (ehl_solver_create: FFTW planning, which
 * lib/convolution.c serializes on its lock), runs a fixed sequence of
 * ehl_solve_continuation and ehl_solve calls, reads the profiles, frees the
 * solver, and runs one ehl_compute (which creates and frees three solvers
 * inside).  Each job runs once serially in the main thread (the
 * reference), then in pairs on two threads at once, in several rounds with
 * the pairs rotated, so that creation, planning, solves and frees of the
 * two threads interleave.  Every numeric field of every result (all but
 * wall_s), the status, the message and the profiles must be the same bit
 * for bit: the solves are deterministic (FFTW_ESTIMATE plans), so any
 * difference is shared state between the threads. */
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ehl.h"
#include "tap.h"

#define STEPS 4   /* solves per job (plus one ehl_compute)        */
#define ROUNDS 4  /* rounds of two concurrent jobs                */
#define NJOBS 4

typedef struct {
  const char *name;
  ehl_substrate substrate;
  size_t n;
  double Lambda[STEPS]; /* [0]: continuation from cold; others: ehl_solve */
  double T;
} job_spec;

static const job_spec jobs[NJOBS] = {
    {"thick n=2048", EHL_THICK, 2048, {0.5, 0.4, 0.3, 0.35}, 0.1},
    {"thin n=1500", EHL_THIN, 1500, {3.0, 2.5, 2.0, 2.2}, -0.2},
    {"thick n=1536", EHL_THICK, 1536, {20.0, 18.0, 15.0, 16.0}, 0.0},
    {"thick n=2048 (same size as job 0)", EHL_THICK, 2048,
     {0.05, 0.06, 0.07, 0.065}, 0.3},
};

/* The jobs of each round's two threads: thick with thin, thin with thick,
 * two thick of different sizes, two thick of the same size. */
static const int pairs[ROUNDS][2] = {{0, 1}, {1, 3}, {2, 3}, {0, 3}};

/* Everything a job produced that must not depend on the thread. */
typedef struct {
  int status[STEPS + 1];
  ehl_result res[STEPS + 1]; /* [STEPS]: the ehl_compute */
  double *profile;           /* x, p, h, delta after the last ehl_solve */
  size_t n;
  int create_status;
} job_out;

static void run_job(const job_spec *j, job_out *out)
{
  ehl_options o;
  ehl_solver *s = NULL;
  memset(out, 0, sizeof *out);
  ehl_options_default(&o);
  o.problem.substrate = j->substrate;
  o.tuning.n = j->n;
  out->create_status = ehl_solver_create(&o, j->Lambda[0], &s);
  if (out->create_status != EHL_SUCCESS)
    return;
  for (int k = 0; k < STEPS; k++)
    out->status[k] = k == 0 ? ehl_solve_continuation(s, j->Lambda[k], j->T,
                                                     &out->res[k])
                            : ehl_solve(s, j->Lambda[k], j->T, &out->res[k]);
  out->n = ehl_solver_size(s);
  out->profile = malloc(4 * out->n * sizeof(double));
  if (out->profile)
    ehl_solver_profile(s, out->profile, out->profile + out->n,
                       out->profile + 2 * out->n, out->profile + 3 * out->n);
  ehl_solver_free(s);
  /* ehl_compute on a small grid: three solvers made and freed inside */
  o.tuning.n = j->n / 2;
  out->status[STEPS] = ehl_compute(&o, j->Lambda[STEPS - 1], j->T,
                                   &out->res[STEPS]);
}

static void free_out(job_out *out)
{
  free(out->profile);
  out->profile = NULL;
}

/* The numeric fields of a result, wall_s excluded, as one array (compared
 * bit for bit: memcmp, so that NaN == NaN and -0 != +0). */
#define NFIELDS 40
static size_t fields(const ehl_result *r, double *f)
{
  size_t k = 0;
  const ehl_estimate *e[] = {&r->c, &r->A, &r->B, &r->E, &r->h_min,
                             &r->x_h_min, &r->h0, &r->p_max, &r->x_p_max,
                             &r->Omega, &r->lambda, &r->D};
  for (size_t i = 0; i < sizeof e / sizeof e[0]; i++) {
    f[k++] = e[i]->value;
    f[k++] = e[i]->error;
  }
  f[k++] = r->Lambda;
  f[k++] = r->T;
  f[k++] = r->load_error;
  f[k++] = r->flux_error;
  f[k++] = r->x_min;
  f[k++] = r->x_max;
  f[k++] = r->residual;
  f[k++] = r->observed_order;
  f[k++] = (double)r->converged;
  f[k++] = (double)r->substrate;
  f[k++] = (double)r->n;
  f[k++] = (double)r->newton_iterations;
  f[k++] = (double)r->krylov_iterations;
  f[k++] = (double)r->continuation_steps;
  f[k++] = (double)r->convolutions;
  return k;
}

/* 0 if a and b agree bit for bit; else the index of the first differing
 * step plus one, with a description in why. */
static int compare(const job_out *a, const job_out *b, char *why, size_t len)
{
  double fa[NFIELDS], fb[NFIELDS];
  if (a->create_status != b->create_status) {
    snprintf(why, len, "create status %d vs %d", a->create_status,
             b->create_status);
    return 1;
  }
  for (int k = 0; k <= STEPS; k++) {
    size_t m = fields(&a->res[k], fa);
    fields(&b->res[k], fb);
    if (a->status[k] != b->status[k] ||
        memcmp(fa, fb, m * sizeof *fa) != 0 ||
        strcmp(a->res[k].message, b->res[k].message) != 0) {
      size_t i = 0;
      while (i < m && memcmp(&fa[i], &fb[i], sizeof *fa) == 0)
        i++;
      snprintf(why, len, "step %d: status %d vs %d, field %zu %.17g vs %.17g",
               k, a->status[k], b->status[k], i, i < m ? fa[i] : 0.0,
               i < m ? fb[i] : 0.0);
      return k + 1;
    }
  }
  if (a->n != b->n || !a->profile || !b->profile ||
      memcmp(a->profile, b->profile, 4 * a->n * sizeof(double)) != 0) {
    snprintf(why, len, "profiles differ");
    return STEPS + 2;
  }
  return 0;
}

typedef struct {
  const job_spec *job;
  job_out out;
  pthread_barrier_t *start;
} thread_arg;

static void *thread_main(void *p)
{
  thread_arg *a = p;
  pthread_barrier_wait(a->start); /* both threads begin together */
  run_job(a->job, &a->out);
  return NULL;
}

/* ehl_parallel_map: every index once, commits in index order on the
 * calling thread, a nonzero commit stops it, and the worker threads block
 * the signals.  The bodies take unequal time (index % 7 sleeps), so that
 * they finish out of order. */
#define MAP_COUNT 200
typedef struct {
  int runs[MAP_COUNT], order[MAP_COUNT], blocked[MAP_COUNT];
  int commits, stop_at;
  pthread_t caller;
} map_probe;

static void map_body(size_t i, void *data)
{
  map_probe *m = data;
  sigset_t now;
  struct timespec t = {0, (long)(i % 7) * 200000L};
  nanosleep(&t, NULL);
  pthread_sigmask(SIG_BLOCK, NULL, &now);
  m->runs[i]++;
  m->blocked[i] = pthread_equal(pthread_self(), m->caller) ||
                  sigismember(&now, SIGINT) == 1;
}

static int map_commit(size_t i, void *data)
{
  map_probe *m = data;
  if (!pthread_equal(pthread_self(), m->caller) || m->runs[i] != 1)
    return -1;
  m->order[m->commits++] = (int)i;
  return (int)i == m->stop_at ? 42 : 0;
}

static void parallel_map(void)
{
  for (int threads = 1; threads <= 4; threads *= 2) {
    for (int with_commit = 0; with_commit < 2; with_commit++) {
      map_probe m;
      int rc, once = 1, in_order = 1, blocked = 1;
      memset(&m, 0, sizeof m);
      m.caller = pthread_self();
      m.stop_at = -1;
      rc = ehl_parallel_map(MAP_COUNT, threads, map_body,
                            with_commit ? map_commit : NULL, &m);
      for (int i = 0; i < MAP_COUNT; i++) {
        once &= m.runs[i] == 1;
        blocked &= m.blocked[i];
        if (with_commit)
          in_order &= m.order[i] == i;
      }
      ok(rc == 0 && once && in_order && blocked &&
             (!with_commit || m.commits == MAP_COUNT),
         "ehl_parallel_map, %d threads%s: each of %d indices once%s, the "
         "workers' signals blocked (status %d)", threads,
         with_commit ? ", with commit" : "", MAP_COUNT,
         with_commit ? ", committed in order on the calling thread" : "", rc);
    }
  }
  {
    map_probe m;
    int rc, at_most_once = 1;
    memset(&m, 0, sizeof m);
    m.caller = pthread_self();
    m.stop_at = 50;
    rc = ehl_parallel_map(MAP_COUNT, 4, map_body, map_commit, &m);
    for (int i = 0; i < MAP_COUNT; i++)
      at_most_once &= m.runs[i] <= 1;
    ok(rc == 42 && m.commits == 51 && at_most_once,
       "ehl_parallel_map: a commit's nonzero return (42 at index 50) stops "
       "the map: status %d, %d commits, no index run twice", rc, m.commits);
  }
}

int main(void)
{
  job_out ref[NJOBS];
  int all_converged = 1;

  parallel_map();

  for (int j = 0; j < NJOBS; j++) {
    run_job(&jobs[j], &ref[j]);
    for (int k = 0; k <= STEPS; k++)
      all_converged &= ref[j].status[k] == EHL_SUCCESS;
  }
  ok(all_converged, "serial reference: every solve of the %d jobs converges "
     "(so the comparison is of real solutions)", NJOBS);

  for (int round = 0; round < ROUNDS; round++) {
    pthread_t tid[2];
    thread_arg arg[2];
    pthread_barrier_t start;
    int started[2] = {0, 0};
    pthread_barrier_init(&start, NULL, 2);
    for (int t = 0; t < 2; t++) {
      arg[t].job = &jobs[pairs[round][t]];
      arg[t].start = &start;
    }
    for (int t = 0; t < 2; t++)
      started[t] = pthread_create(&tid[t], NULL, thread_main, &arg[t]) == 0;
    if (!started[0] || !started[1]) {
      printf("Bail out! pthread_create failed\n");
      return 1;
    }
    for (int t = 0; t < 2; t++)
      pthread_join(tid[t], NULL);
    pthread_barrier_destroy(&start);
    for (int t = 0; t < 2; t++) {
      char why[256] = "";
      int j = (int)(arg[t].job - jobs);
      int d = compare(&ref[j], &arg[t].out, why, sizeof why);
      ok(d == 0, "round %d thread %d, job '%s' (%d solves, ehl_compute, "
         "profiles): bit-identical to the serial run%s%s", round, t,
         arg[t].job->name, STEPS, d ? ": " : "", why);
      free_out(&arg[t].out);
    }
  }
  for (int j = 0; j < NJOBS; j++)
    free_out(&ref[j]);
  return tap_done();
}
