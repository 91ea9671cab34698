/* tap.h -- a minimal Test Anything Protocol emitter for the test programs.
 *
 * Each assertion prints one line naming the quantity, the reference and the
 * tolerance with its reason, e.g.
 *   ok 7 - FFT vs direct n=4096: rel 3.1e-16 <= 1e-13 (50 eps log n)
 * Call tap_done() last: it prints the plan and returns the exit status. */
#ifndef EHL_TAP_H
#define EHL_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

static int tap_count = 0;
static int tap_failed = 0;

static int tap_vok(int cond, const char *fmt, va_list ap)
{
  tap_count++;
  if (!cond)
    tap_failed++;
  printf("%s %d - ", cond ? "ok" : "not ok", tap_count);
  vprintf(fmt, ap);
  printf("\n");
  fflush(stdout);
  return cond;
}

/* ok(cond, description...) */
__attribute__((unused)) static int ok(int cond, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  tap_vok(cond, fmt, ap);
  va_end(ap);
  return cond;
}

/* ok_todo(cond, reason, description...): a known shortfall, TAP's TODO
 * directive.  "not ok ... # TODO" is an expected failure (XFAIL); once the
 * target is met the line reads "ok ... # TODO", an unexpected pass (XPASS)
 * that fails the run, so the directive is removed with the fix. */
__attribute__((unused)) static int ok_todo(int cond, const char *reason,
                                           const char *fmt, ...)
{
  va_list ap;
  tap_count++;
  printf("%s %d - ", cond ? "ok" : "not ok", tap_count);
  va_start(ap, fmt);
  vprintf(fmt, ap);
  va_end(ap);
  printf(" # TODO %s\n", reason);
  fflush(stdout);
  return cond;
}

/* diag(...) : a comment line, not a test. */
__attribute__((unused)) static void diag(const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  printf("# ");
  vprintf(fmt, ap);
  printf("\n");
  va_end(ap);
  fflush(stdout);
}

/* One comparison line: "ok N - what: got G want W <kind> E <= TOL". */
static int tap_compare(int cond, double got, double want, const char *kind,
                       double err, double tol, const char *fmt, va_list ap)
{
  tap_count++;
  if (!cond)
    tap_failed++;
  printf("%s %d - ", cond ? "ok" : "not ok", tap_count);
  vprintf(fmt, ap);
  printf(": got %.12g want %.12g %s %.2e <= %.2e\n", got, want, kind, err, tol);
  fflush(stdout);
  return cond;
}

/* is_rel(got, want, tol, what...) : |got - want| <= tol |want|, printed. */
__attribute__((unused)) static int is_rel(double got, double want, double tol,
                                          const char *fmt, ...)
{
  double rel = fabs(got - want) / (want != 0 ? fabs(want) : 1.0);
  va_list ap;
  int cond;
  va_start(ap, fmt);
  cond = tap_compare(isfinite(got) && rel <= tol, got, want, "rel", rel, tol,
                     fmt, ap);
  va_end(ap);
  return cond;
}

/* is_abs(got, want, tol, what...) : |got - want| <= tol, printed. */
__attribute__((unused)) static int is_abs(double got, double want, double tol,
                                          const char *fmt, ...)
{
  double err = fabs(got - want);
  va_list ap;
  int cond;
  va_start(ap, fmt);
  cond = tap_compare(isfinite(got) && err <= tol, got, want, "abs", err, tol,
                     fmt, ap);
  va_end(ap);
  return cond;
}

static int tap_done(void)
{
  printf("1..%d\n", tap_count);
  return tap_failed ? 1 : 0;
}

#endif /* EHL_TAP_H */
