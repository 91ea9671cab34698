/* bench_util.c -- clock, repeats, power-law fit, forked measurements and
 * the machine description for ehl-bench (see bench_util.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_fit.h>

#include "bench_util.h"

double bench_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

void bench_add(bench_samples *b, double t)
{
  if (b->count < BENCH_MAX_SAMPLES)
    b->t[b->count++] = t;
}

double bench_min(const bench_samples *b)
{
  double m = INFINITY;
  for (int i = 0; i < b->count; i++)
    m = fmin(m, b->t[i]);
  return b->count ? m : NAN;
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

double bench_median(const bench_samples *b)
{
  double t[BENCH_MAX_SAMPLES];
  if (!b->count)
    return NAN;
  memcpy(t, b->t, (size_t)b->count * sizeof(double));
  qsort(t, (size_t)b->count, sizeof(double), cmp_double);
  return b->count % 2 ? t[b->count / 2]
                      : 0.5 * (t[b->count / 2 - 1] + t[b->count / 2]);
}

void bench_repeat(void (*fn)(void *), void *arg, int min_reps,
                  double min_total, bench_samples *out)
{
  double total = 0.0;
  out->count = 0;
  while (out->count < BENCH_MAX_SAMPLES &&
         (out->count < min_reps || total < min_total)) {
    double t0 = bench_now(), dt;
    fn(arg);
    dt = bench_now() - t0;
    bench_add(out, dt);
    total += dt;
  }
}

int bench_fit_power(size_t m, const double *x, const double *y, double *k,
                    double *C)
{
  double lx[64], ly[64], c0, c1, cov00, cov01, cov11, sumsq;
  size_t used = 0;
  for (size_t i = 0; i < m && used < 64; i++)
    if (x[i] > 0 && y[i] > 0 && isfinite(y[i])) {
      lx[used] = log(x[i]);
      ly[used] = log(y[i]);
      used++;
    }
  *k = *C = NAN;
  if (used < 2 || gsl_fit_linear(lx, 1, ly, 1, used, &c0, &c1, &cov00, &cov01,
                                 &cov11, &sumsq) != 0)
    return (int)used;
  *k = c1;
  *C = exp(c0);
  return (int)used;
}

static long maxrss_kb(void)
{
  struct rusage ru;
  return getrusage(RUSAGE_SELF, &ru) == 0 ? ru.ru_maxrss : -1;
}

/* read exactly size bytes (the child writes them in one piece) */
static int read_all(int fd, void *buf, size_t size)
{
  char *p = buf;
  while (size > 0) {
    ssize_t r = read(fd, p, size);
    if (r < 0 && errno == EINTR)
      continue;
    if (r <= 0)
      return -1;
    p += r;
    size -= (size_t)r;
  }
  return 0;
}

int bench_in_child(void (*fn)(void *arg, void *out), void *arg, void *out,
                   size_t size, unsigned limit_s, long *peak_kb,
                   long *base_kb, int *timed_out)
{
  int fd[2], status = 0, got;
  long rss[2] = {-1, -1};
  pid_t pid;
  *timed_out = 0;
  fflush(NULL); /* the child must not repeat buffered output */
  if (pipe(fd) != 0)
    return -1;
  pid = fork();
  if (pid < 0) {
    close(fd[0]);
    close(fd[1]);
    return -1;
  }
  if (pid == 0) { /* child: measure, report, leave without atexit */
    close(fd[0]);
    alarm(limit_s);
    rss[1] = maxrss_kb();
    fn(arg, out);
    rss[0] = maxrss_kb();
    if (write(fd[1], rss, sizeof rss) != (ssize_t)sizeof rss ||
        write(fd[1], out, size) != (ssize_t)size)
      _exit(1);
    _exit(0);
  }
  close(fd[1]);
  got = read_all(fd[0], rss, sizeof rss) == 0 && read_all(fd[0], out, size) == 0;
  close(fd[0]);
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
    ;
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
    *timed_out = 1;
  *peak_kb = rss[0];
  *base_kb = rss[1];
  return got && WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : -1;
}

void bench_machine_get(bench_machine *m)
{
  FILE *f = fopen("/proc/cpuinfo", "r");
  char line[256];
  time_t now = time(NULL);
  const char *ob = getenv("OPENBLAS_NUM_THREADS");
  m->nproc = sysconf(_SC_NPROCESSORS_ONLN);
  snprintf(m->cpu, sizeof m->cpu, "unknown");
  while (f && fgets(line, sizeof line, f)) {
    char *colon = strchr(line, ':');
    if (strncmp(line, "model name", 10) == 0 && colon) {
      colon += strspn(colon + 1, " \t") + 1;
      colon[strcspn(colon, "\n")] = '\0';
      snprintf(m->cpu, sizeof m->cpu, "%s", colon);
      break;
    }
  }
  if (f)
    fclose(f);
  snprintf(m->loadavg, sizeof m->loadavg, "unknown");
  if ((f = fopen("/proc/loadavg", "r")) != NULL) {
    double l1, l5, l15;
    if (fscanf(f, "%lf %lf %lf", &l1, &l5, &l15) == 3)
      snprintf(m->loadavg, sizeof m->loadavg, "%.2f %.2f %.2f", l1, l5, l15);
    fclose(f);
  }
  strftime(m->date, sizeof m->date, "%Y-%m-%d %H:%M:%S %Z", localtime(&now));
  snprintf(m->openblas_threads, sizeof m->openblas_threads, "%s",
           ob ? ob : "unset: 1 (the programs' default, apps/blas_threads.h)");
}
