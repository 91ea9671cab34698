/* status.c -- status texts, the failure hook, version and default options. */
#define _DEFAULT_SOURCE /* madvise, posix_memalign */
#include <fftw3.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/mman.h>

#include "ehl_version.h"
#include "solver_impl.h"

/* One table keeps codes and texts in step (the SUNDIALS X-macro idea). */
#define EHL_STATUS_TABLE(ENTRY)                                              \
  ENTRY(EHL_SUCCESS, "success")                                              \
  ENTRY(EHL_EINVAL, "invalid argument (out of range, NaN or inf)")           \
  ENTRY(EHL_ENOMEM, "out of memory")                                         \
  ENTRY(EHL_EIO, "file cannot be written")                                   \
  ENTRY(EHL_ENOCONV, "Newton iteration did not converge")                    \
  ENTRY(EHL_ELINSOLVE, "linear solver or preconditioner failed")             \
  ENTRY(EHL_ERESIDUAL, "residual undefined (film thickness h <= 0)")         \
  ENTRY(EHL_EEXTERNAL, "FFTW, KINSOL or LAPACKE error")                      \
  ENTRY(EHL_EACCURACY,                                                       \
        "requested accuracy not reached (grid limit, or a finer grid did "   \
        "not converge)")

const char *ehl_strerror(int status)
{
#define EHL_STATUS_CASE(code, text)                                          \
  case code:                                                                 \
    return text;
  switch (status) {
    EHL_STATUS_TABLE(EHL_STATUS_CASE)
  default:
    return "unknown status code";
  }
#undef EHL_STATUS_CASE
}

const char *ehl_version(void) { return EHL_VERSION_STRING; }

/* Every failure with a detail passes here: one breakpoint catches them all
 * (the idea of gsl_error). */
int ehl_fail(ehl_solver *s, int status, const char *fmt, ...)
{
  if (s) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(s->errmsg, sizeof s->errmsg, fmt, ap);
    va_end(ap);
  }
  return status;
}

const char *ehl_substrate_name(ehl_substrate s)
{
  return s == EHL_THICK   ? "thick"
         : s == EHL_THIN  ? "thin"
         : s == EHL_LAYER ? "layer"
                          : NULL;
}

void ehl_options_default(ehl_options *opts)
{
  opts->problem.substrate = EHL_THICK;
  opts->tuning.n = 0;
  opts->problem.x_min = 0.0;
  opts->problem.x_max = 0.0;
  opts->problem.domain_factor = 0.0;
  opts->driver.tol = 1e-6;
  opts->tuning.method = EHL_NEWTON_KRYLOV;
  opts->tuning.scheme = EHL_SCHEME_AUTO;
  opts->tuning.grid = EHL_GRID_UNIFORM;
  opts->problem.farfield = 1;
  opts->problem.thickness = 0.0;
  opts->problem.poisson = 0.5;
  opts->problem.base = EHL_BASE_BONDED;
  opts->problem.cavitation = EHL_CAVITATION_NONE;
  opts->problem.cavity_pressure = 0.0;
  opts->tuning.rtol = 1e-10;
  opts->tuning.max_newton = 30;
  opts->tuning.krylov_dim = 40;
  opts->tuning.precond_band = 8;
  opts->tuning.precond_coarse = -1;
  opts->tuning.precond_hodlr = 1;
  opts->tuning.exact_jv = 1;
  opts->driver.max_n = (size_t)1 << 19;
  opts->tuning.max_convolutions = 0;
  opts->tuning.fftw_flags = FFTW_ESTIMATE;
  opts->tuning.verbose = 0;
}

/* The n x n matrices of the graded grid (the kernel matrix, the dense
 * Jacobian: 80 MB each at 3201 nodes) are written once per grid, and the
 * first touch of each 4 KB page was a fifth of a solve (perf, Lambda =
 * 1e-10: page faults 20%).  Aligned to 2 MB and advised as huge pages
 * (where the kernel allows it: transparent_hugepage "madvise" or
 * "always"), they fault 512 times less.  free() releases them. */
#define HUGE_PAGE ((size_t)2 << 20)
void *ehl_big_alloc(size_t bytes)
{
  void *p = NULL;
  if (bytes < 2 * HUGE_PAGE)
    return malloc(bytes);
  if (posix_memalign(&p, HUGE_PAGE, bytes) != 0)
    return NULL;
#ifdef MADV_HUGEPAGE
  madvise(p, bytes, MADV_HUGEPAGE); /* advice only: no error matters */
#endif
  return p;
}

double *ehl_grow_buffer(double **buf, size_t *cap, size_t count)
{
  if (count > *cap) {
    double *b = realloc(*buf, count * sizeof *b);
    if (!b)
      return NULL;
    *buf = b;
    *cap = count;
  }
  return *buf;
}
