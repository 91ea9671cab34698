/* ehl_kernel.h -- the log-kernel deflection of the thick substrate (eq. E
 * of doc/model.md): its exact influence coefficients and their fast
 * products, public for benchmarks and for other solvers.
 *
 * For a piecewise-linear pressure with nodal values p_j on a uniform grid
 * x_j = x_0 + j dx, j = 0..n-1, the deflection at node i is exactly
 *
 *     delta_i = (2/pi) Int ln|x_i - s| p(s) ds = sum_j K[|i-j|] p_j,
 *
 * K[k] = (2/pi) dx ( ln dx + Phi(k+1) - 2 Phi(k) + Phi(k-1) ),
 * Phi(t) = t^2 ln|t| / 2 - 3 t^2 / 4  (Phi'' = ln|t|, Phi(0) = 0),
 *
 * the hat function integrated against the kernel.  For large k the second
 * difference cancels badly and is replaced by its series
 * ln k - sum_{m even} 2 / (m (m+1) (m+2)) k^-m (lib/influence.c: switch
 * at k = 5, nine terms, K within a few ulp for all k).
 * The Toeplitz product is evaluated by a zero-padded real FFT of length
 * m = smallest 2^a 3^b 5^c >= 2n - 2 (no wrap-around: convolution.c), and by a direct
 * O(n^2) sum kept as the reference. */
#ifndef EHL_KERNEL_H
#define EHL_KERNEL_H

#include <stddef.h>

/* Influence coefficients K[0..n-1] for spacing dx > 0. */
void ehl_influence(size_t n, double dx, double *K);

typedef struct ehl_conv ehl_conv;

/* Plan the FFT convolution for n points of spacing dx (FFTW planner flags,
 * e.g. FFTW_ESTIMATE; FFTW_MEASURE plans faster transforms but takes
 * seconds to minutes for large n).  Returns 0; EHL_EINVAL (and *out = NULL)
 * for out == NULL, n == 0, n too large for FFTW's int lengths, or dx not
 * finite and > 0; EHL_ENOMEM; EHL_EEXTERNAL if FFTW returns no plan (e.g.
 * FFTW_WISDOM_ONLY without wisdom).  Serialized on an internal lock (FFTW
 * planning is not thread-safe); FFTW calls the application makes itself
 * are outside that lock. */
int ehl_conv_create(size_t n, double dx, unsigned fftw_flags, ehl_conv **out);

/* The same for the Toeplitz coefficients of any kernel: influence(data, n,
 * dx, K) writes K[0..n-1] and returns 0 (ehl_conv_create: ehl_influence,
 * the half-space's); its nonzero return fails the call with that status. */
int ehl_conv_create_with(size_t n, double dx, unsigned fftw_flags,
                         int (*influence)(const void *data, size_t n,
                                          double dx, double *K),
                         const void *data, ehl_conv **out);

/* delta[i] = sum_j K[|i-j|] p[j], i = 0..n-1.  p and delta may alias.
 * Thread-safe for distinct ehl_conv objects. */
void ehl_conv_apply(ehl_conv *c, const double *p, double *delta);

/* The coefficients the plan was built from (n entries, owned by c). */
const double *ehl_conv_coefficients(const ehl_conv *c);

/* NULL-safe. */
void ehl_conv_free(ehl_conv *c);

/* Reference: the same product as a direct O(n^2) sum, in plain double
 * (error <= about n eps max_i sum_j |K p_j|).  p and delta must not
 * overlap. */
void ehl_conv_direct(size_t n, const double *K, const double *p,
                     double *delta);

/* The exact influence coefficients of piecewise-linear hats on the
 * nodes x[0] < ... < x[n-1] (any spacing): kmat (n x n, row-major) gets
 * K(m, j) = (2/pi) Int ln|x_m - s| hat_j(s) ds, the half-space deflection
 * at node m of a unit pressure at node j (doc/model.md, eq. E), in closed
 * form (lib/graded.c).  O(n^2), on the cores online.  Returns 0 or
 * EHL_ENOMEM. */
int ehl_hat_kernel_matrix(size_t n, const double *x, double *kmat);

#endif /* EHL_KERNEL_H */
