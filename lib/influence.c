/* influence.c -- exact influence coefficients of the log kernel (eq. E).
 *
 * K[k] = (2/pi) Int ln|x_i - s| hat_j(s) ds, k = |i - j|, for the hat
 * function of node j on a uniform grid of spacing dx.  With s = x_j + u dx,
 *
 *     K[k] = (2/pi) dx ( ln dx + b(k) ),
 *     b(k) = Int_{-1}^{1} ln|k - u| (1 - |u|) du
 *          = Phi(k+1) - 2 Phi(k) + Phi(k-1),
 *     Phi(t) = t^2 ln|t| / 2 - 3 t^2 / 4,  Phi(0) = 0   (Phi'' = ln|t|).
 *
 * Evaluation.  The Phi terms are ~k^2 ln k while b is ~ln k, so the second
 * difference as written loses about eps k^2 (measured against a __float128
 * evaluation: 2.6 ulp at k = 3, 17 ulp at k = 6, 47 ulp at k = 8).  The
 * t^2 terms give exactly -3/2, and ln(k +- 1) = ln k + log1p(+-1/k), so
 *
 *     b(k) = ln k + ((k+1)^2 log1p(1/k) + (k-1)^2 log1p(-1/k)) / 2 - 3/2,
 *
 * which still cancels terms of size k down to ln k - 1/(12 k^2) (error
 * ~eps k) but measures 1.5, 1.6, 1.0 ulp at k = 2, 3, 4.  b(0) = -3/2 and
 * b(1) = 2 ln 2 - 3/2 directly.  For k >= 5 we use the Taylor series of
 * ln(1 - u/k) (convergent for k > 1),
 *
 *     b(k) = ln k - sum_{m = 2, 4, ...} c_m k^-m,  c_m = 2 / (m (m+1) (m+2)).
 *
 * Truncation: keeping m = 2..18 (nine terms), the first omitted term at the
 * switch is c_20 5^-20 = 2.3e-18, far below the target 1e-15 ln 5 and below
 * an ulp of b(5) = 1.61; it only shrinks as k grows (eight terms would leave
 * c_18 5^-18 = 7.6e-17: enough, with less margin).
 *
 * Measured against __float128 for dx = 1 (k = 0..100, then every 997th k up
 * to 2^21): K within 3.2 ulp everywhere (the worst, k = 4 and k = 1, from
 * the closed form), within 1.5 ulp for k >= 5, where the series adds at
 * most k^-2 / 12 to a correctly rounded log. */
#include <math.h>
#include <stddef.h>

#include "ehl_kernel.h"

/* First k at which the series replaces the closed form (see above). */
enum { SERIES_FROM = 5 };

/* M_PI and M_LN2 are not C99. */
static const double TWO_OVER_PI = 0.63661977236758134307553505349006;
static const double LN2 = 0.69314718055994530941723212145818;

/* b(k) - ln k in the log1p form above, k = 2, 3, 4. */
static double closed_tail(double k)
{
  return ((k + 1) * (k + 1) * log1p(1 / k) + (k - 1) * (k - 1) * log1p(-1 / k))
             / 2 - 1.5;
}

/* b(k) - ln k by the series: c_m = 1 / (m (m+1) (m+2) / 2), m = 2..18. */
static double series_tail(double k)
{
  static const double c[] = {1.0 / 12,   1.0 / 60,   1.0 / 168,
                             1.0 / 360,  1.0 / 660,  1.0 / 1092,
                             1.0 / 1680, 1.0 / 2448, 1.0 / 3420};
  const double r = 1.0 / (k * k);
  double s = 0.0;
  int i;

  for (i = (int)(sizeof c / sizeof c[0]) - 1; i >= 0; i--)
    s = (s + c[i]) * r;   /* Horner in r = k^-2 */
  return -s;
}

void ehl_influence(size_t n, double dx, double *K)
{
  const double scale = TWO_OVER_PI * dx;
  const double ln_dx = log(dx);
  size_t k;

  if (n > 0)
    K[0] = scale * (ln_dx - 1.5);
  if (n > 1)
    K[1] = scale * (ln_dx + (2 * LN2 - 1.5));
  /* ln(k dx) in one log: no cancellation between ln dx and ln k where the
   * coefficient changes sign (k dx near 1). */
  for (k = 2; k < n && k < SERIES_FROM; k++)
    K[k] = scale * (log((double)k * dx) + closed_tail((double)k));
  for (; k < n; k++)
    K[k] = scale * (log((double)k * dx) + series_tail((double)k));
}
