/* jv_check.h -- a product J v against the dense J, for the tests of
 * ehl_jtimes (t-dense, t-cavitation). */
#ifndef EHL_JV_CHECK_H
#define EHL_JV_CHECK_H

#include <float.h>
#include <math.h>
#include <stddef.h>

/* max over the rows of |(J v)_i - Jv_i| / (eps (|J| |v|)_i), J M x M row
 * major: two sums of M products each differ by at most 2 M of it */
static inline double jv_error_eps(size_t M, const double *J, const double *v,
                                  const double *Jv)
{
  double worst = 0.0;
  for (size_t i = 0; i < M; i++) {
    double dot = 0.0, mag = 0.0;
    for (size_t j = 0; j < M; j++) {
      dot += J[i * M + j] * v[j];
      mag += fabs(J[i * M + j] * v[j]);
    }
    if (mag > 0)
      worst = fmax(worst, fabs(dot - Jv[i]) / (mag * DBL_EPSILON));
  }
  return worst;
}

#endif
