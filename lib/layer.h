/* layer.h -- the kernel of an elastic layer of thickness D (in units of the
 * contact half-width a) on a rigid base: the substrate between the
 * half-space (D -> inf) and the Winkler coating (D -> 0), doc/model.md
 * sec. 7: T, K_D, and the exact coefficients of piecewise-linear hats on
 * uniform and on graded nodes.  Internal; the model table that puts it to
 * the solver (through model.h's create/destroy and data) is the next step
 * (issue 18).
 *
 * In the units of the half-space (x/a, p/p_max, h/(a^2/2R)) the
 * deflection's transform is delta^(k) = -(2/|k|) T(|k| D) p^(k), the
 * half-space's being T = 1, with (bonded base)
 *
 *   T(t) = [(3-4nu) sinh 2t - 2t] / [(3-4nu) cosh 2t + 2t^2 + (1-2nu)^2
 *          + 4(1-nu)^2],
 *
 * and T_s(t) = (cosh 2t - 1) / (sinh 2t + 2t) on a frictionless base.  Its
 * kernel, delta = Int K_D(x - s) p(s) ds, is
 *
 *   K_D(x) = -(2/pi) Int_0^inf T(kD) cos(kx) / k dk
 *          = (2/pi) ln|x| - (1/pi) ln(x^2 + D^2) - (2/pi) S(|x| / D),
 *
 *   S(xi) = Int_0^inf g(u) cos(u xi) du,  g(u) = (T(u) - 1 + e^-u) / u,
 *
 * (the split uses Int_0^inf (1 - e^-u) cos(u xi) / u du = ln(1 + 1/xi^2)
 * / 2): the half-space's log kernel, the closed-form log of a point D off
 * the axis, and a smooth rest.  g is finite at 0 and decays like e^-u, so
 * S is even and analytic; K_D decays exponentially beyond a few D (the
 * layer's compliance is finite at k = 0: Int K_D = -s with s = (1-2nu) D /
 * (1-nu)^2, the Winkler law), and S is taken as -ln(1 + 1/xi^2) / 2 beyond
 * xi = EHL_LAYER_XI_MAX, where K_D is below 1e-18 (measured decay e^-0.9 xi
 * at nu = 0.3, e^-0.73 xi at nu = 1/2: 6e-14 at xi = 40). */
#ifndef EHL_LAYER_H
#define EHL_LAYER_H

#include <stddef.h>

#include "ehl.h"

/* ehl_layer_base: ehl.h */

/* beyond xi = |x| / D this far, K_D is zero to double precision */
#define EHL_LAYER_XI_MAX 60.0

/* T(t), t >= 0, for Poisson's ratio nu in [0, 1/2] */
double ehl_layer_transfer(double t, double nu, ehl_layer_base base);

typedef struct ehl_layer_kernel ehl_layer_kernel;

/* S tabulated for nu and base (piecewise Chebyshev series of GSL from
 * GSL's QAWF Fourier integrals, made on the cores online: 0.2 s), and
 * short series of the smooth parts fitted to it.  The tables depend on
 * (nu, base) alone: the process keeps those of the first 16 pairs until it
 * exits (made under a lock, then read-only), so a second kernel of the
 * same nu and base, at any D, costs nothing.  EHL_EINVAL for nu outside
 * [0, 1/2] or D not finite and > 0, EHL_ENOMEM, EHL_EEXTERNAL if a
 * quadrature fails. */
int ehl_layer_kernel_create(double D, double nu, ehl_layer_base base,
                            ehl_layer_kernel **out);
void ehl_layer_kernel_free(ehl_layer_kernel *k);

/* S(xi), from the table; ehl_layer_S_direct: the same by quadrature */
double ehl_layer_S(const ehl_layer_kernel *k, double xi);
double ehl_layer_S_direct(double xi, double nu, ehl_layer_base base);

/* K_D(x), x != 0 */
double ehl_layer_kernel_at(const ehl_layer_kernel *k, double x);

/* The fitted series the hat coefficients use (degree 10 on pieces of width
 * 1/8 in xi, fitted to the table of S; t-layer checks them against it):
 * rho(xi) = -(1/pi) ln(1 + xi^2) - (2/pi) S(xi), so that K_D = (2/pi)
 * ln(|x| / D) + rho(|x| / D), for |xi| < 64; and K_D(x) itself (from
 * |x| = 2D on a series of its own, below it by the log and rho). */
double ehl_layer_rho_fit(const ehl_layer_kernel *k, double xi);
double ehl_layer_kernel_fit(const ehl_layer_kernel *k, double x);

/* The Toeplitz coefficients of piecewise-linear hats on a uniform grid of
 * spacing dx: K[m] = Int K_D(m dx - s) hat_0(s) ds, m = 0..n-1 (the layer's
 * counterpart of ehl_influence).  0, or EHL_EEXTERNAL if a quadrature
 * fails. */
int ehl_layer_influence(const ehl_layer_kernel *k, size_t n, double dx,
                        double *K);

/* The same for hats on any increasing nodes x[0..n-1]: the n x n matrix
 * K(m, j) = Int K_D(x_m - s) hat_j(s) ds, row major (graded.c's
 * counterpart; on the cores online, half the rows if the nodes are
 * symmetric about 0), and the deflection of nodal p at any point xq.
 * Only intervals within XI_MAX D of x_m are visited (a binary search);
 * within 2D the log in closed form and rho, beyond it K_D by
 * Gauss-Legendre with the order chosen from the panel's width over D
 * (layer.c).  Returns 0. */
int ehl_layer_hat_matrix(const ehl_layer_kernel *k, size_t n, const double *x,
                         double *kmat);
double ehl_layer_deflection_at(const ehl_layer_kernel *k, size_t n,
                               const double *x, const double *p, double xq);

/* The same for a piecewise-quadratic pressure: on each interval the hats
 * less (p''_e / 2) (s - x_e)(x_e+1 - s), p''_e the mean of the second
 * differences at its two nodes (the ends' clamped to their neighbours').
 * For the incompressible thin layer, whose kernel is (4/3) D^3 d^2/dx^2
 * at wavelengths beyond D, hats put a spike into the deflection at every
 * kink; the quadratic leaves kinks of O(h^3) only (layer.c, doc/model.md
 * sec. 7).  Returns 0. */
int ehl_layer_quadratic_matrix(const ehl_layer_kernel *k, size_t n,
                               const double *x, double *kmat);
double ehl_layer_quadratic_deflection_at(const ehl_layer_kernel *k, size_t n,
                                         const double *x, const double *p,
                                         double xq);

/* The deflection at xm of the bubble (s - a)(b - s) on [a, b] (0 on the
 * rest of the line): the log's moments in closed form, the rest as the
 * hats' (layer.c); and its reference, each bubble a superposition of tents
 * (exact hats) by Gauss-Legendre of points points over the apex. */
double ehl_layer_bubble(const ehl_layer_kernel *k, double xm, double a,
                        double b);
double ehl_layer_bubble_reference(const ehl_layer_kernel *k, double xm,
                                  double a, double b, int points);

/* The first method, kept as the reference (t-layer): every interval whole,
 * the off-axis log by complex-log primitives, S from its Chebyshev table
 * by Gauss-Legendre (3 or 5 points, or panels of D/2 with 16); about 100
 * times slower.  Returns 0. */
int ehl_layer_hat_matrix_reference(const ehl_layer_kernel *k, size_t n,
                                   const double *x, double *kmat);

#endif /* EHL_LAYER_H */
