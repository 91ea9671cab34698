/* layer_dry.h -- the dry contact of the elastic layer (layer.h, doc/model.md
 * sec. 7): the half-width b, the indentation c and the pressure of a rigid
 * cylinder pressed on a layer of thickness D with no liquid, in the units
 * of the half-space (x/a, p/p_max, h/(a^2/2R)).  Internal: the layer's
 * substrate table takes b to place its nodes and p as its starting guess
 * and smooth reference.
 *
 * On |x| <= b the gap h = x^2 - c - delta(x) vanishes, delta = Int K_D p;
 * p >= 0 there, p = 0 outside, h > 0 outside, and Int p = load.  Its
 * limits (tests/t-layer-dry): Hertz for D -> inf (b -> sqrt(2 load/pi),
 * c growing like (2/pi) ln D times the load); the Winkler law for D -> 0,
 * nu < 1/2 (p = (b^2 - x^2)/s, b^3 = 3 s load / 4, s = (1-2nu) D/(1-nu)^2);
 * the incompressible thin layer for D -> 0, nu = 1/2 (delta = (4/3) D^3
 * p'': p = (b^2 - x^2)^2 / (16 D^3), c = b^2/3, b^5 = 15 D^3 load).
 *
 * Method (layer_dry.c): p = a_s / sqrt(1 - t^2) + sum_n a_n sqrt(1 - t^2)
 * U_2n(t), t = x/b, collocated at Chebyshev points; the log part of K_D in
 * closed form, the smooth rest by Gauss-Legendre panels; b is the root of
 * the edge coefficient a_s(b) (regula falsi, then the secant). */
#ifndef EHL_LAYER_DRY_H
#define EHL_LAYER_DRY_H

#include <stddef.h>

#include "layer.h"

typedef struct {
  double b;      /* half-width of the dry contact (units of a) */
  double c;      /* its indentation: h = x^2 - c - delta = 0 on |x| <= b */
  size_t m;      /* nodes of the pressure table */
  double *x, *p; /* p(x_i) on [-b, b], x_i = -b cos(pi i/(m-1)), p = 0 at
                    the ends */
  size_t n_modes; /* the series behind the table: with x = b cos(theta), */
  double *a;      /* p = sum_n a[n] sin((2n+1) theta), n < n_modes */
} ehl_layer_dry;

/* The dry contact under `load` (pi/2: the half-space's own load) of the
 * layer whose kernel k was made with thickness D and Poisson ratio nu (D
 * is checked against k, nu only steers the first guess).  *out is
 * overwritten, not freed, on success only (free it with
 * ehl_layer_dry_free).  EHL_EINVAL for a NULL
 * argument, D or load not finite and > 0, nu outside [0, 1/2] or D not
 * k's; EHL_ENOMEM; EHL_EEXTERNAL if LAPACKE fails; EHL_ENOCONV if no
 * half-width is found or the contact found is not admissible (p < 0
 * inside or h < 0 outside).  Accuracy: |b - b_exact| / b below 1e-8
 * from D = 1e-3 to 1e3 (tests/t-layer-dry: the series doubled). */
int ehl_layer_dry_contact(const ehl_layer_kernel *k, double D, double nu,
                          double load, ehl_layer_dry *out);

/* The same with n_modes terms of the series (0: chosen from D/b, as
 * ehl_layer_dry_contact does; above 512, EHL_EINVAL): for the tests'
 * convergence checks. */
int ehl_layer_dry_contact_n(const ehl_layer_kernel *k, double D, double nu,
                            double load, size_t n_modes, ehl_layer_dry *out);

/* p(x) from the series; 0 outside |x| < b */
double ehl_layer_dry_pressure(const ehl_layer_dry *d, double x);

/* The gap h(x) = x^2 - c - delta(x) of the contact d at any x (0 inside
 * to the collocation's accuracy, > 0 outside); k and D as above. */
double ehl_layer_dry_gap(const ehl_layer_kernel *k, double D,
                         const ehl_layer_dry *d, double x);

/* frees the arrays and zeroes *d; NULL-safe */
void ehl_layer_dry_free(ehl_layer_dry *d);

#endif /* EHL_LAYER_DRY_H */
