/* t-api.c -- bad input through the library API (issue 7): NULL pointers,
 * NaN, inf, negative, zero and extreme Lambda and T, tolerances out of
 * range, grid sizes 0, 1, 2, 15, 2^40, SIZE_MAX, absurd domains, invalid
 * enums and limits.  Each bad call must return the documented status
 * (ehl.h: > 0 a bad call, nothing was changed), leave the solver's state
 * bit for bit as it was, leave the caller's result untouched (ehl_solve,
 * ehl_solve_continuation), and the solver must still solve afterwards.
 * Valid but extreme inputs (Lambda = 5e-324 or DBL_MAX, T = 1e308, a domain
 * of +-1e200) must either be refused or give a clean result: converged with
 * every number finite, or a negative status with a message.
 *
 * Calls that might crash or exhaust memory run in a child process, so that
 * a crash is one "not ok" line and the rest of the file still runs. */
#define _XOPEN_SOURCE 700 /* fork, M_PI */

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "solver_impl.h"
#include "tap.h"

/* Under AddressSanitizer (configure --enable-sanitizers) a huge calloc
 * returns NULL, as with the C library, instead of aborting: the library's
 * own out-of-memory path is what is tested.  Unused without ASan. */
const char *__asan_default_options(void);
const char *__asan_default_options(void)
{
  return "allocator_may_return_null=1";
}

#define N 256
static ehl_solver *S;      /* the shared solver, converged at Lambda = 1 */
static double *saved;      /* its state before each bad call              */
static double c_good;      /* its c at Lambda = 1                         */

static void save_state(void)
{
  memcpy(saved, N_VGetArrayPointer(S->u), (N + 1) * sizeof *saved);
}

static int state_unchanged(void)
{
  return memcmp(saved, N_VGetArrayPointer(S->u), (N + 1) * sizeof *saved) == 0;
}

static int all_finite(const ehl_result *r)
{
  const ehl_estimate *e[] = {&r->c, &r->A, &r->B, &r->E, &r->h_min,
                             &r->x_h_min, &r->h0, &r->p_max, &r->x_p_max,
                             &r->Omega, &r->lambda, &r->D};
  for (size_t i = 0; i < sizeof e / sizeof e[0]; i++)
    if (!isfinite(e[i]->value) || !isfinite(e[i]->error))
      return 0;
  return isfinite(r->Lambda) && isfinite(r->T) && isfinite(r->load_error) &&
         isfinite(r->flux_error) && isfinite(r->residual) &&
         isfinite(r->x_min) && isfinite(r->x_max) &&
         isfinite(r->observed_order) && isfinite(r->wall_s);
}

/* The shared solver still solves at Lambda = 1 and finds the same c. */
static void still_solves(const char *after)
{
  ehl_result r;
  int rc = ehl_solve(S, 1.0, 0.0, &r);
  ok(rc == EHL_SUCCESS && r.converged && fabs(r.c.value - c_good) <= 1e-9,
     "after %s: the solver solves Lambda=1 again (status %d, c %.12g vs "
     "%.12g, within 1e-9 = 10 rtol)", after, rc, r.c.value, c_good);
}

/* A bad call of ehl_solve or ehl_solve_continuation: EHL_EINVAL, result
 * untouched, state unchanged. */
static void bad_solve(int continuation, ehl_solver *s, double Lambda, double T,
                      int null_res, const char *what)
{
  ehl_result r, before;
  int rc;
  memset(&r, 0x5a, sizeof r);
  before = r;
  save_state();
  rc = continuation ? ehl_solve_continuation(s, Lambda, T, null_res ? NULL : &r)
                    : ehl_solve(s, Lambda, T, null_res ? NULL : &r);
  ok(rc == EHL_EINVAL && memcmp(&r, &before, sizeof r) == 0 &&
         state_unchanged(),
     "%s(%s): EHL_EINVAL (got %d), result and state untouched",
     continuation ? "ehl_solve_continuation" : "ehl_solve", what, rc);
}

/* ehl_solver_create with options changed by the caller: want one of the
 * two statuses (want2 < 0: only want), *out NULL on failure. */
static void bad_create(const ehl_options *o, double hint, int want, int want2,
                       const char *what)
{
  ehl_solver *s = (ehl_solver *)&s; /* garbage in: must become NULL */
  ehl_options copy = *o;
  int rc = ehl_solver_create(o, hint, &s);
  ok((rc == want || rc == want2) && s == NULL &&
         memcmp(&copy, o, sizeof copy) == 0,
     "ehl_solver_create(%s): %s (got %d), *out = NULL, options untouched",
     what, ehl_strerror(want), rc);
  if (rc == EHL_SUCCESS)
    ehl_solver_free(s);
}

/* Run f in a child process; returns its exit status, or 128 + signal. */
static int in_child(int (*f)(const void *), const void *arg)
{
  pid_t pid;
  int ws;
  fflush(stdout);
  pid = fork();
  if (pid == 0)
    _exit(f(arg));
  if (pid < 0)
    return f(arg); /* no fork: run here */
  while (waitpid(pid, &ws, 0) < 0)
    ;
  return WIFEXITED(ws) ? WEXITSTATUS(ws) : 128 + WTERMSIG(ws);
}

/* child: create only; exit status = 10 + status code (EINVAL 11, ENOMEM
 * 12, SUCCESS 10, EEXTERNAL 6) */
static int child_create(const void *arg)
{
  ehl_solver *s = NULL;
  int rc = ehl_solver_create(arg, 1.0, &s);
  ehl_solver_free(s);
  return 10 + rc;
}

static void null_pointers(void)
{
  ehl_options o;
  ehl_result r;
  double x[N];
  ehl_options_default(&o);
  o.tuning.n = N;
  ok(ehl_solver_create(&o, 1.0, NULL) == EHL_EINVAL,
     "ehl_solver_create(out = NULL): EHL_EINVAL");
  bad_solve(0, NULL, 1.0, 0.0, 0, "s = NULL");
  bad_solve(1, NULL, 1.0, 0.0, 0, "s = NULL");
  bad_solve(0, S, 1.0, 0.0, 1, "res = NULL");
  bad_solve(1, S, 1.0, 0.0, 1, "res = NULL");
  ok(ehl_solver_profile(NULL, x, x, x, x) == EHL_EINVAL,
     "ehl_solver_profile(s = NULL): EHL_EINVAL");
  save_state();
  ok(ehl_solver_profile(S, NULL, NULL, NULL, NULL) == EHL_SUCCESS &&
         state_unchanged(),
     "ehl_solver_profile(all arrays NULL): success, state untouched");
  ok(ehl_solver_size(NULL) == 0, "ehl_solver_size(NULL) = 0");
  ok(ehl_solver_last_error(NULL) != NULL &&
         ehl_solver_last_error(NULL)[0] == '\0',
     "ehl_solver_last_error(NULL) = \"\"");
  ehl_solver_free(NULL);
  ok(1, "ehl_solver_free(NULL) is a no-op");
  ok(ehl_compute(&o, 1.0, 0.0, NULL) == EHL_EINVAL,
     "ehl_compute(res = NULL): EHL_EINVAL");
  memset(&r, 0x5a, sizeof r);
  ok(ehl_compute(NULL, -1.0, 0.0, &r) == EHL_EINVAL && !r.converged &&
         r.message[0] != '\0',
     "ehl_compute(opts = NULL, Lambda = -1): EHL_EINVAL with a message "
     "('%s')", r.message);
  ok(strcmp(ehl_strerror(INT_MIN), "unknown status code") == 0 &&
         strcmp(ehl_strerror(INT_MAX), "unknown status code") == 0,
     "ehl_strerror(INT_MIN), (INT_MAX): \"unknown status code\"");
  {
    int known = 1;
    for (int k = -5; k <= 3; k++)
      known &= ehl_strerror(k) != NULL &&
               strcmp(ehl_strerror(k), "unknown status code") != 0;
    ok(known, "ehl_strerror knows every code -5..3");
  }
  ok(ehl_version() != NULL && ehl_version()[0] != '\0', "ehl_version: '%s'",
     ehl_version());
}

static void bad_numbers(void)
{
  const double bad_L[] = {NAN, -NAN, INFINITY, -INFINITY, -1.0, 0.0, -0.0,
                          -DBL_MIN, -DBL_MAX};
  const double bad_T[] = {NAN, INFINITY, -INFINITY};
  char what[64];
  for (size_t i = 0; i < sizeof bad_L / sizeof bad_L[0]; i++) {
    snprintf(what, sizeof what, "Lambda = %g", bad_L[i]);
    bad_solve(0, S, bad_L[i], 0.0, 0, what);
    bad_solve(1, S, bad_L[i], 0.0, 0, what);
  }
  for (size_t i = 0; i < sizeof bad_T / sizeof bad_T[0]; i++) {
    snprintf(what, sizeof what, "T = %g", bad_T[i]);
    bad_solve(0, S, 1.0, bad_T[i], 0, what);
    bad_solve(1, S, 1.0, bad_T[i], 0, what);
  }
  still_solves("the bad Lambda and T");

  /* ehl_compute: refused with a message, *finest NULL */
  {
    struct {
      double Lambda, T, tol;
      size_t n, max_n;
      const char *what;
    } c[] = {
        {NAN, 0, 1e-6, 64, 0, "Lambda = NaN"},
        {0, 0, 1e-6, 64, 0, "Lambda = 0"},
        {INFINITY, 0, 1e-6, 64, 0, "Lambda = inf"},
        {1, NAN, 1e-6, 64, 0, "T = NaN"},
        {1, -INFINITY, 1e-6, 64, 0, "T = -inf"},
        {1, 0, 0, 0, 0, "tol = 0"},
        {1, 0, -1e-6, 0, 0, "tol = -1e-6"},
        {1, 0, 1, 0, 0, "tol = 1"},
        {1, 0, NAN, 0, 0, "tol = NaN"},
        {1, 0, INFINITY, 0, 0, "tol = inf"},
        {1, 0, 1e-6, 1, 0, "n = 1"},
        {1, 0, 1e-6, 2, 0, "n = 2"},
        {1, 0, 1e-6, 15, 0, "n = 15"},
        {1, 0, 1e-6, (size_t)1 << 40, 0, "n = 2^40"},
        {1, 0, 1e-6, SIZE_MAX, 0, "n = SIZE_MAX"},
        {1, 0, 1e-6, 0, 63, "max_n = 63"},
        {1, 0, 1e-6, 0, 1, "max_n = 1"},
    };
    for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
      ehl_options o;
      ehl_result r;
      int rc;
      ehl_options_default(&o);
      o.tuning.n = c[i].n;
      o.driver.tol = c[i].tol;
      if (c[i].max_n)
        o.driver.max_n = c[i].max_n;
      memset(&r, 0x5a, sizeof r);
      rc = ehl_compute(&o, c[i].Lambda, c[i].T, &r);
      ok(rc == EHL_EINVAL && !r.converged && r.message[0] != '\0' &&
             strlen(r.message) < sizeof r.message,
         "ehl_compute(%s): EHL_EINVAL (got %d), message '%s'", c[i].what, rc,
         rc == EHL_EINVAL ? r.message : "");
    }
  }
}

static void bad_options(void)
{
  ehl_options d, o;
  memset(&d, 0, sizeof d); /* padding too: bad_create compares bytes */
  ehl_options_default(&d);
  d.tuning.n = N;
  /* grid sizes */
  {
    size_t sizes[] = {1, 2, 7, 15, ((size_t)1 << 26) + 1, (size_t)1 << 40,
                      SIZE_MAX};
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
      char what[48];
      o = d;
      o.tuning.n = sizes[i];
      snprintf(what, sizeof what, "n = %zu", sizes[i]);
      /* ehl.h: opts->tuning.n must be >= 16 here */
      bad_create(&o, 1.0, EHL_EINVAL, -1, what);
    }
  }
  /* tolerances and limits */
#define BAD(field, value, label)                                             \
  do {                                                                       \
    o = d;                                                                   \
    o.field = value;                                                         \
    bad_create(&o, 1.0, EHL_EINVAL, -1, label);                              \
  } while (0)
  BAD(tuning.rtol, 0.0, "rtol = 0");
  BAD(tuning.rtol, -1e-10, "rtol = -1e-10");
  BAD(tuning.rtol, 1.0, "rtol = 1");
  BAD(tuning.rtol, 2.0, "rtol = 2");
  BAD(tuning.rtol, NAN, "rtol = NaN");
  BAD(tuning.rtol, INFINITY, "rtol = inf");
  BAD(tuning.max_newton, 0, "max_newton = 0");
  BAD(tuning.max_newton, -1, "max_newton = -1");
  BAD(tuning.krylov_dim, 0, "krylov_dim = 0");
  BAD(tuning.krylov_dim, INT_MIN, "krylov_dim = INT_MIN");
  BAD(tuning.max_convolutions, -1, "max_convolutions = -1");
  BAD(tuning.max_convolutions, LONG_MIN, "max_convolutions = LONG_MIN");
  BAD(tuning.precond_band, -2, "precond_band = -2");
  BAD(tuning.precond_band, INT_MIN, "precond_band = INT_MIN");
  BAD(tuning.precond_coarse, -2, "precond_coarse = -2");
  BAD(tuning.precond_coarse, 1025, "precond_coarse = 1025");
  BAD(tuning.precond_coarse, INT_MIN, "precond_coarse = INT_MIN");
  /* invalid enums */
  BAD(problem.substrate, (ehl_substrate)2, "substrate = 2");
  BAD(problem.substrate, (ehl_substrate)-1, "substrate = -1");
  BAD(tuning.method, (ehl_method)7, "method = 7");
  BAD(tuning.scheme, (ehl_scheme)5, "scheme = 5");
  BAD(tuning.scheme, (ehl_scheme)-1, "scheme = -1");
  /* absurd domains */
  BAD(problem.domain_factor, 1.0, "domain_factor = 1 (< 2)");
  BAD(problem.domain_factor, -8.0, "domain_factor = -8");
  BAD(problem.domain_factor, 1e4, "domain_factor = 1e4 (> 1e3)");
  BAD(problem.domain_factor, NAN, "domain_factor = NaN");
  BAD(problem.domain_factor, INFINITY, "domain_factor = inf");
#undef BAD
  {
    struct {
      double lo, hi;
      const char *what;
    } dom[] = {
        {-0.5, 3, "x = [-0.5, 3] (contact not inside)"},
        {-3, 0.5, "x = [-3, 0.5]"},
        {3, -3, "x = [3, -3] (reversed)"},
        {-1, 1, "x = [-1, 1] (the contact's edge)"},
        {0, 5, "x = [0, 5]"},
        {NAN, 5, "x_min = NaN"},
        {-5, NAN, "x_max = NaN"},
        {-INFINITY, INFINITY, "x = [-inf, inf]"},
        {-1e308, 1e308, "x = [-1e308, 1e308] (x_max - x_min overflows)"},
    };
    for (size_t i = 0; i < sizeof dom / sizeof dom[0]; i++) {
      o = d;
      o.problem.x_min = dom[i].lo;
      o.problem.x_max = dom[i].hi;
      char what[96];
      snprintf(what, sizeof what, "thick, %s", dom[i].what);
      bad_create(&o, 1.0, EHL_EINVAL, -1, what);
      o.problem.substrate = EHL_THIN;
      snprintf(what, sizeof what, "thin, %s", dom[i].what);
      bad_create(&o, 1.0, EHL_EINVAL, -1, what);
    }
  }
  /* the Lambda hint */
  {
    double hints[] = {NAN, INFINITY, 0.0, -1.0, -INFINITY};
    for (size_t i = 0; i < sizeof hints / sizeof hints[0]; i++) {
      char what[48];
      snprintf(what, sizeof what, "Lambda_hint = %g", hints[i]);
      bad_create(&d, hints[i], EHL_EINVAL, -1, what);
    }
  }
  /* FFTW_WISDOM_ONLY (1U << 21) without wisdom: kernel.h says the planner
   * returns no plan, EHL_EEXTERNAL */
  o = d;
  o.tuning.fftw_flags = 1U << 21;
  bad_create(&o, 1.0, EHL_EEXTERNAL, -1, "fftw_flags = FFTW_WISDOM_ONLY");
  /* limits so large that the workspaces cannot exist: the solver must say
   * so (EINVAL or ENOMEM) instead of overflowing int arithmetic or
   * allocating without bound.  In a child process: a crash is one line. */
  {
    struct {
      int band, krylov;
      const char *what;
    } big[] = {
        {INT_MAX, 40, "precond_band = INT_MAX"},
        {INT_MAX - 2, 40, "precond_band = INT_MAX - 2"},
        {8, INT_MAX, "krylov_dim = INT_MAX"},
    };
    for (size_t i = 0; i < sizeof big / sizeof big[0]; i++) {
      int st;
      o = d;
      o.tuning.precond_band = big[i].band;
      o.tuning.krylov_dim = big[i].krylov;
      st = in_child(child_create, &o);
      ok(st == 10 + EHL_EINVAL || st == 10 + EHL_ENOMEM,
         "ehl_solver_create(%s): EHL_EINVAL or EHL_ENOMEM (child exit %d = "
         "%s)", big[i].what, st,
         st >= 128 ? "killed by a signal" : ehl_strerror(st - 10));
    }
  }
  still_solves("the refused options");
}

/* Valid but extreme inputs: refused, or a clean outcome. */
static void clean_outcome(int rc, const ehl_result *r, const char *what)
{
  int good = rc == EHL_EINVAL ||
             (rc == EHL_SUCCESS && r->converged && all_finite(r)) ||
             (rc < 0 && !r->converged && r->message[0] != '\0' &&
              all_finite(r));
  ok(good, "%s: refused, or a clean outcome (status %d, converged %d, all "
     "finite %d, '%.60s')", what, rc, r->converged, all_finite(r), r->message);
}

static void extreme_values(void)
{
  const double L[] = {5e-324, DBL_MIN, 1e-300, 1e300, DBL_MAX};
  ehl_result r;
  int rc;
  char what[80];
  for (size_t i = 0; i < sizeof L / sizeof L[0]; i++) {
    memset(&r, 0, sizeof r);
    rc = ehl_solve(S, L[i], 0.0, &r);
    snprintf(what, sizeof what, "ehl_solve(Lambda = %g)", L[i]);
    clean_outcome(rc, &r, what);
    if (rc != EHL_SUCCESS)
      still_solves(what);
  }
  for (size_t i = 0; i < sizeof L / sizeof L[0]; i += 2) {
    ehl_solver *s = NULL;
    ehl_options o;
    ehl_options_default(&o);
    o.tuning.n = N;
    memset(&r, 0, sizeof r);
    rc = ehl_solver_create(&o, L[i], &s);
    if (rc == EHL_SUCCESS)
      rc = ehl_solve_continuation(s, L[i], 0.0, &r);
    snprintf(what, sizeof what, "create + continuation at Lambda = %g", L[i]);
    clean_outcome(rc, &r, what);
    ehl_solver_free(s);
  }
  /* a huge torque: Omega = (Lambda/2)(1 - (3A - 6 pi T)/B) overflows */
  memset(&r, 0, sizeof r);
  rc = ehl_solve(S, 1.0, 1e308, &r);
  clean_outcome(rc, &r, "ehl_solve(Lambda = 1, T = 1e308)");
  memset(&r, 0, sizeof r);
  rc = ehl_solve(S, 1.0, -DBL_MAX, &r);
  clean_outcome(rc, &r, "ehl_solve(Lambda = 1, T = -DBL_MAX)");
  still_solves("the extreme torques");
  /* a finite but absurd domain: x^2 overflows */
  {
    ehl_options o;
    ehl_solver *s = NULL;
    ehl_options_default(&o);
    o.tuning.n = N;
    o.problem.x_min = -1e200;
    o.problem.x_max = 1e200;
    for (int sub = 0; sub < 2; sub++) {
      o.problem.substrate = sub ? EHL_THIN : EHL_THICK;
      memset(&r, 0, sizeof r);
      rc = ehl_solver_create(&o, 1.0, &s);
      if (rc == EHL_SUCCESS)
        rc = ehl_solve_continuation(s, 1.0, 0.0, &r);
      snprintf(what, sizeof what, "%s, x = [-1e200, 1e200]",
               sub ? "thin" : "thick");
      clean_outcome(rc, &r, what);
      ehl_solver_free(s);
      s = NULL;
    }
  }
  /* compute: an unreachable tolerance within a small max_n */
  {
    ehl_options o;
    ehl_options_default(&o);
    o.driver.tol = 1e-300;
    o.driver.max_n = 512;
    o.problem.domain_factor =
        4; /* [-4, 4]: n/4 = 64 points resolve the contact */
    memset(&r, 0, sizeof r);
    rc = ehl_compute(&o, 1.0, 0.0, &r);
    ok(rc == EHL_EACCURACY && r.message[0] != '\0' && all_finite(&r),
       "ehl_compute(tol = 1e-300, max_n = 512): EHL_EACCURACY with finite "
       "numbers and a message (status %d: '%.70s')", rc, r.message);
  }
}

/* A failed continuation reports its whole path (ehl.h: wall_s is the time
 * of the whole call): here the thin coating's attempt at the target and the
 * cold start at Lambda = 0.1 both stop at max_newton = 6. */
static void failed_path_totals(void)
{
  ehl_options o;
  ehl_result r;
  ehl_solver *s = NULL;
  double Lambda = 8.2e-4, t0, t1;
  struct timespec ts;
  int rc;
  ehl_options_default(&o);
  o.problem.substrate = EHL_THIN;
  o.tuning.n = 8192;
  o.tuning.max_newton = 6;
  rc = ehl_solver_create(&o, Lambda, &s);
  clock_gettime(CLOCK_MONOTONIC, &ts);
  t0 = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
  rc = rc ? rc : ehl_solve_continuation(s, Lambda, 0.0, &r);
  clock_gettime(CLOCK_MONOTONIC, &ts);
  t1 = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
  ok(rc < 0 && r.continuation_steps == 2 && r.newton_iterations > 6 &&
         r.wall_s >= 0.5 * (t1 - t0) && r.wall_s <= t1 - t0,
     "failed thin continuation, max_newton = 6: %d attempts, %d Newton "
     "steps, wall_s %.3f s of the call's %.3f s (status %d)",
     r.continuation_steps, r.newton_iterations, r.wall_s, t1 - t0, rc);
  ehl_solver_free(s);
}

/* The work budget (ehl_options.max_convolutions) bounds every call: the
 * count a call reports is exactly what it needs (one convolution less and
 * it stops, with the same numbers otherwise), and a path that would run
 * long stops at the budget with a clean failure. */
static void work_budget(void)
{
  ehl_options o;
  ehl_result r, r1;
  ehl_solver *s = NULL;
  long need;
  int rc;
  ehl_options_default(&o);
  o.tuning.n = N;
  /* a solve that converges: exactly its reported count suffices */
  rc = ehl_solver_create(&o, 1.0, &s);
  rc = rc ? rc : ehl_solve_continuation(s, 1.0, 0.0, &r);
  ehl_solver_free(s);
  need = r.total_convolutions;
  ok(rc == EHL_SUCCESS && need >= r.convolutions && need > 0,
     "continuation to Lambda = 1 on n = %d: %ld convolutions in all, %ld in "
     "its last solve", N, need, r.convolutions);
  o.tuning.max_convolutions = need;
  s = NULL;
  rc = ehl_solver_create(&o, 1.0, &s);
  rc = rc ? rc : ehl_solve_continuation(s, 1.0, 0.0, &r1);
  ok(rc == EHL_SUCCESS && r1.total_convolutions == need &&
         r1.c.value == r.c.value && r1.B.value == r.B.value,
     "max_convolutions = %ld (its count): the same solve, bit for bit", need);
  ehl_solver_free(s);
  /* half of it: KINSOL's callbacks refuse to go on */
  o.tuning.max_convolutions = need / 2;
  s = NULL;
  rc = ehl_solver_create(&o, 1.0, &s);
  rc = rc ? rc : ehl_solve_continuation(s, 1.0, 0.0, &r1);
  ok(rc == EHL_ENOCONV && !r1.converged &&
         r1.total_convolutions == need / 2 && all_finite(&r1) &&
         strstr(r1.message, "work limit") != NULL,
     "max_convolutions = %ld: EHL_ENOCONV after exactly that many, '%.80s'",
     need / 2, r1.message);
  ehl_solver_free(s);

  /* ehl_compute: one budget for all its grids */
  o.tuning.max_convolutions = 0;
  o.tuning.n = 512;
  rc = ehl_compute(&o, 1.0, 0.0, &r);
  need = r.total_convolutions;
  o.tuning.max_convolutions = need / 2;
  rc = rc ? rc : ehl_compute(&o, 1.0, 0.0, &r1);
  ok(rc == EHL_ENOCONV && !r1.converged &&
         r1.total_convolutions == need / 2 && all_finite(&r1) &&
         strstr(r1.message, "work limit") != NULL,
     "ehl_compute(n = 512, max_convolutions = %ld, half the %ld it needs): "
     "EHL_ENOCONV, '%.60s'", need / 2, need, r1.message);
  o.tuning.max_convolutions = need;
  rc = ehl_compute(&o, 1.0, 0.0, &r1);
  ok(rc == EHL_SUCCESS && r1.c.value == r.c.value &&
         r1.c.error == r.c.error && r1.total_convolutions == need,
     "ehl_compute with max_convolutions = %ld: the same c = %.12g +- %.1e",
     need, r1.c.value, r1.c.error);

  /* an under-resolved path (n = 1024 cannot resolve Lambda = 1e-5; without
   * a budget the continuation spends about 4000 convolutions before it
   * gives up): it stops at the budget */
  o.tuning.n = 1024;
  o.tuning.max_convolutions = 1000;
  s = NULL;
  rc = ehl_solver_create(&o, 1e-5, &s);
  rc = rc ? rc : ehl_solve_continuation(s, 1e-5, 0.0, &r1);
  ok(rc == EHL_ENOCONV && r1.total_convolutions == 1000 &&
         strstr(r1.message, "work limit") != NULL && all_finite(&r1),
     "continuation to Lambda = 1e-5 on n = 1024 with max_convolutions = "
     "1000: stops after %ld, '%.70s'", r1.total_convolutions, r1.message);
  /* the budget is per call: the next call has all of it again */
  rc = ehl_solve_continuation(s, 1e-5, 0.0, &r1);
  ok(rc == EHL_ENOCONV && r1.total_convolutions == 1000 &&
         strstr(r1.message, "work limit") != NULL,
     "the same call again: a fresh budget, spent again (%ld)",
     r1.total_convolutions);
  ehl_solver_free(s);
}

/* Two results the same bit for bit apart from the call's own time: every
 * field, each double by its bytes (a NaN equals itself), not the struct's
 * padding. */
static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

static int same_estimate(const ehl_estimate *a, const ehl_estimate *b)
{
  return same_bits(a->value, b->value) && same_bits(a->error, b->error) &&
         same_bits(a->discretization, b->discretization) &&
         same_bits(a->domain, b->domain) && same_bits(a->solver, b->solver);
}

static int same_result(const ehl_result *a, const ehl_result *b)
{
  const ehl_estimate *ea[] = {&a->c, &a->A, &a->B, &a->E, &a->h_min,
                              &a->x_h_min, &a->h0, &a->p_max, &a->x_p_max,
                              &a->outlet_offset, &a->inlet_width,
                              &a->x_rupture, &a->cavitated_length,
                              &a->Omega, &a->lambda, &a->D};
  const ehl_estimate *eb[] = {&b->c, &b->A, &b->B, &b->E, &b->h_min,
                              &b->x_h_min, &b->h0, &b->p_max, &b->x_p_max,
                              &b->outlet_offset, &b->inlet_width,
                              &b->x_rupture, &b->cavitated_length,
                              &b->Omega, &b->lambda, &b->D};
  for (size_t i = 0; i < sizeof ea / sizeof ea[0]; i++)
    if (!same_estimate(ea[i], eb[i]))
      return 0;
  return a->converged == b->converged && a->substrate == b->substrate &&
         same_bits(a->Lambda, b->Lambda) && same_bits(a->T, b->T) &&
         same_bits(a->load_error, b->load_error) &&
         same_bits(a->flux_error, b->flux_error) &&
         same_bits(a->x_min, b->x_min) && same_bits(a->x_max, b->x_max) &&
         a->n == b->n && a->nodes == b->nodes && a->grid == b->grid &&
         same_bits(a->dx_min, b->dx_min) &&
         a->newton_iterations == b->newton_iterations &&
         a->krylov_iterations == b->krylov_iterations &&
         a->continuation_steps == b->continuation_steps &&
         a->convolutions == b->convolutions &&
         a->total_convolutions == b->total_convolutions &&
         same_bits(a->residual, b->residual) &&
         same_bits(a->observed_order, b->observed_order) &&
         a->error_levels == b->error_levels &&
         strcmp(a->message, b->message) == 0 &&
         same_bits(a->thickness, b->thickness) &&
         same_bits(a->poisson, b->poisson) && a->base == b->base &&
         same_bits(a->contact_halfwidth, b->contact_halfwidth);
}

/* The refinement family: a call at the same Lambda and another torque
 * solves nothing and gives what a new family gives; a call's result does
 * not depend on the calls before it; the finest solver is readable while
 * levels are kept. */
static void family(void)
{
  ehl_options o;
  ehl_family *f = NULL;
  ehl_result r0, rT, fresh, other, again;
  const double L = 1e-3, T = 0.02;
  int rc;
  ehl_options_default(&o);
  o.tuning.grid = EHL_GRID_GRADED;
  ok(ehl_family_create(&o, NULL) == EHL_EINVAL,
     "ehl_family_create(out = NULL): EHL_EINVAL");
  ok(ehl_family_compute(NULL, L, 0.0, &r0) == EHL_EINVAL,
     "ehl_family_compute(f = NULL): EHL_EINVAL");
  ok(ehl_family_finest(NULL) == NULL, "ehl_family_finest(NULL) = NULL");
  ehl_family_free(NULL);
  rc = ehl_family_create(&o, &f);
  ok(rc == EHL_SUCCESS && ehl_family_finest(f) == NULL,
     "a new family: no finest solver yet");
  memset(&r0, 0, sizeof r0);
  memset(&rT, 0, sizeof rT);
  memset(&fresh, 0, sizeof fresh);
  rc = rc ? rc : ehl_family_compute(f, L, 0.0, &r0);
  ok(rc == EHL_SUCCESS && ehl_family_finest(f) != NULL &&
         ehl_solver_size(ehl_family_finest(f)) == r0.nodes,
     "family at Lambda = %g: success (%d), finest solver of %zu nodes", L,
     rc, r0.nodes);
  rc = rc ? rc : ehl_family_compute(f, L, T, &rT);
  ehl_compute(&o, L, T, &fresh);
  ok(rc == EHL_SUCCESS && same_result(&rT, &fresh) && rT.T == T &&
         rT.Omega.value != r0.Omega.value,
     "the same Lambda at T = %g: the result of a new family bit for bit "
     "(Omega %.12g +- %.1e, against %.12g at T = 0), in %.2g s against "
     "%.2g s", T, rT.Omega.value, rT.Omega.error, r0.Omega.value, rT.wall_s,
     fresh.wall_s);
  rc = rc ? rc : ehl_family_compute(f, 0.1, 0.0, &other);
  rc = rc ? rc : ehl_family_compute(f, L, 0.0, &again);
  ok(rc == EHL_SUCCESS && same_result(&again, &r0),
     "Lambda = %g, then 0.1, then %g again: the first result bit for bit", L,
     L);
  rc = ehl_family_compute(f, -1.0, 0.0, &other);
  ok(rc == EHL_EINVAL && ehl_family_finest(f) == NULL && other.message[0],
     "a refused call (Lambda = -1): EHL_EINVAL, no levels kept ('%s')",
     other.message);
  ehl_family_free(f);
}

int main(void)
{
  ehl_options o;
  ehl_result r;
  int rc;
  ehl_options_default(&o);
  o.tuning.n = N;
  saved = malloc((N + 1) * sizeof *saved);
  rc = ehl_solver_create(&o, 1.0, &S);
  if (rc != EHL_SUCCESS || !saved) {
    printf("Bail out! cannot create the n=%d solver (%d)\n", N, rc);
    return 1;
  }
  rc = ehl_solve_continuation(S, 1.0, 0.0, &r);
  if (rc != EHL_SUCCESS) {
    printf("Bail out! the n=%d solver does not solve Lambda=1 (%d)\n", N, rc);
    return 1;
  }
  c_good = r.c.value;
  null_pointers();
  bad_numbers();
  bad_options();
  extreme_values();
  work_budget();
  failed_path_totals();
  family();
  ehl_solver_free(S);
  free(saved);
  return tap_done();
}
