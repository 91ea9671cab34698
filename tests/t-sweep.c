/* t-sweep.c -- ehl_sweep: two threads against one, monotone results, the
 * failure and bad-argument semantics of the header. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "ehl.h"
#include "tap.h"

#define N 1024
#define RTOL 1e-12
#define COUNT 12

static void options(ehl_options *o, ehl_substrate sub)
{
  ehl_options_default(o);
  o->problem.substrate = sub;
  o->tuning.n = N;
  o->tuning.rtol = RTOL;
  o->problem.x_min = -8; /* resolves Lambda = 1e-2 .. 10 with n = 1024 */
  o->problem.x_max = 8;
}

/* Every point passes the same residual test on the same grid and domain:
 * as in t-dense.c, the two sweeps agree to 2 n rtol + n eps (relative). */
static void threads_agree(ehl_substrate sub)
{
  const char *name = sub == EHL_THICK ? "thick" : "thin";
  ehl_options o;
  ehl_result serial[COUNT], par[COUNT];
  double Lambda[COUNT], tol = 2.0 * N * RTOL + N * DBL_EPSILON, worst = 0.0;
  int r1, r2, mono = 1, conv = 1;
  for (int i = 0; i < COUNT; i++) /* 1e-2 .. 10, log-spaced */
    Lambda[i] = pow(10.0, -2.0 + 3.0 * i / (COUNT - 1));
  options(&o, sub);
  r1 = ehl_sweep(&o, Lambda, COUNT, 0.0, 1, serial);
  r2 = ehl_sweep(&o, Lambda, COUNT, 0.0, 2, par);
  ok(r1 == EHL_SUCCESS && r2 == EHL_SUCCESS,
     "%s sweep of %d Lambda in [1e-2, 10], n=%d: threads=1 rc %d, "
     "threads=2 rc %d", name, COUNT, N, r1, r2);
  for (int i = 0; i < COUNT; i++) {
    conv &= serial[i].converged && par[i].converged &&
            serial[i].Lambda == Lambda[i] && par[i].Lambda == Lambda[i];
    worst = fmax(worst, fabs(par[i].c.value - serial[i].c.value) /
                            fabs(serial[i].c.value));
    worst = fmax(worst, fabs(par[i].A.value - serial[i].A.value) /
                            fabs(serial[i].A.value));
    worst = fmax(worst, fabs(par[i].B.value - serial[i].B.value) /
                            fabs(serial[i].B.value));
    if (i > 0) /* doc/model.md sec. 4: c falls from c_dry, A, B grow */
      mono &= serial[i].c.value < serial[i - 1].c.value &&
              serial[i].A.value > serial[i - 1].A.value &&
              serial[i].B.value > serial[i - 1].B.value;
  }
  ok(conv, "%s: every point converged in both sweeps, in list order", name);
  ok(worst <= tol,
     "%s: threads=2 vs threads=1, max relative difference of c, A, B "
     "%.2e <= %.2e (2 n rtol + n eps)", name, worst, tol);
  ok(mono, "%s: c decreasing, A and B increasing in Lambda", name);
}

/* max_newton = 1 cannot reach any point from the cold start: every point
 * fails, the status is that of the first, and each result says so. */
static void failing_points(void)
{
  ehl_options o;
  ehl_result r[4];
  double Lambda[4] = {0.5, 1.0, 2.0, 4.0};
  int rc, all = 1;
  options(&o, EHL_THICK);
  o.tuning.max_newton = 1;
  rc = ehl_sweep(&o, Lambda, 4, 0.0, 2, r);
  for (int i = 0; i < 4; i++)
    all &= !r[i].converged && r[i].message[0] && r[i].Lambda == Lambda[i];
  ok(rc < 0 && all,
     "failing points: rc %d < 0, each result converged = 0 with a message "
     "(\"%.60s\")", rc, r[0].message);
}

static void bad_arguments(void)
{
  ehl_options o;
  ehl_result r[2], before[2];
  double Lambda[2] = {1.0, -1.0}, good[2] = {1.0, 2.0};
  int bad[4];
  options(&o, EHL_THICK);
  memset(r, 0xa5, sizeof r);
  memcpy(before, r, sizeof r);
  bad[0] = ehl_sweep(&o, Lambda, 2, 0.0, 1, r);
  bad[1] = ehl_sweep(&o, good, 2, 0.0, 0, r);
  bad[2] = ehl_sweep(&o, good, 0, 0.0, 1, r);
  o.tuning.n = 0;
  bad[3] = ehl_sweep(&o, good, 2, 0.0, 1, r);
  ok(bad[0] == EHL_EINVAL && bad[1] == EHL_EINVAL && bad[2] == EHL_EINVAL &&
         bad[3] == EHL_EINVAL && memcmp(r, before, sizeof r) == 0,
     "bad arguments (Lambda <= 0, threads 0, count 0, n 0): EHL_EINVAL, "
     "results untouched");
}

int main(void)
{
  threads_agree(EHL_THICK);
  threads_agree(EHL_THIN);
  failing_points();
  bad_arguments();
  return tap_done();
}
