/* model.h -- the substrate model interface: everything a substrate adds
 * to the equations, as one table of constants and operations.  The solver
 * and the drivers ask the table; a new substrate is a new table.
 *
 *   (E) thick: h = x^2 - c - delta,  delta = K p  (the half-space kernel)
 *   (W) thin:  h = x^2 - c + p       (the Winkler coating)
 *
 * The tables are in model.c; ehl_model_of() finds one. */
#ifndef EHL_MODEL_H
#define EHL_MODEL_H

#include "ehl.h"

struct ehl_solver;

typedef struct ehl_model {
  ehl_substrate substrate;
  /* (L): Int p dx = load */
  double load;
  /* the torque balance: Omega = (Lambda/2) (1 - (3 A - k_T T) / B), and
   * the horizontal force D = k_E E + T */
  double k_T, k_E;
  /* the dry contact: c_dry, its half-width (1 but for the layer), and the
   * pressure profile inside it */
  double c_dry;
  double contact_halfwidth;
  double (*dry_pressure)(const struct ehl_model *m, double x);
  /* near dry: the film inside the contact (a first guess), and the edge
   * layers' width: Lambda^layer_exponent (the layer's own between the
   * half-space's and the coating's: edge_width) */
  double (*dry_film)(const struct ehl_model *m, double Lambda);
  double layer_exponent;
  double (*edge_width)(const struct ehl_model *m, double Lambda);
  /* the clustered grid's spacing cap in the contact, 2 h^3 / Lambda ~
   * Lambda^contact_exponent (h ~ Lambda^(3/5) thick, Lambda^(1/2) thin) */
  double contact_exponent;
  /* the rigid (large-Lambda) law of the film h0 = -c */
  double (*rigid_h0)(const struct ehl_model *m, double Lambda);
  /* the far field: h = x^2 - c - far_log ln|x| beyond the domain */
  double far_log;
  /* 1: the film has its constriction at the outlet edge (outlet_offset =
   * x_h_min - 1); 0: it falls monotonically across the contact */
  int outlet_constriction;
  /* 1: the deflection is a kernel over the whole grid (dense or FFT);
   * 0: it is local, delta = -p, and every Jacobian is banded */
  int nonlocal;
  /* the deflection of pressure p, without the far tails' share; being
   * linear, the same call gives the Jacobian's action on a direction */
  void (*deflect)(struct ehl_solver *s, const double *p, double *delta);
  /* a substrate with parameters of its own (a layer's thickness and
   * Poisson ratio) makes them an object from the options, which each
   * solver owns (its model_data) and the kernel's operations below get as
   * data; NULL for the half-space and the coating, which have none */
  int (*create)(const ehl_options *o, void **data);
  void (*destroy)(void *data);
  /* a substrate with parameters: the table of its instance (constants of
   * its own D and nu: the dry contact, the layers' widths, the laws),
   * owned by data; NULL: the table itself serves */
  const struct ehl_model *(*instance)(const void *data);
  const void *data; /* an instance's own data (NULL in the static tables) */
  /* a kernel's exact coefficients for piecewise-linear p (nonlocal only):
   * the Toeplitz K[0..n-1] of a uniform grid of spacing dx (convolution.c),
   * the n x n matrix of hats on nodes x (a graded grid), and the
   * deflection at any point xq between the nodes; 0 or a status */
  int (*influence)(const void *data, size_t n, double dx, double *K);
  int (*hat_matrix)(const void *data, size_t n, const double *x,
                    double *kmat);
  double (*deflection_at)(const void *data, size_t n, const double *x,
                          const double *p, double xq);
  /* the first uniform grid of the automatic refinement (before it grows
   * with the boundary layers' resolution) */
  size_t uniform_start;
  /* the graded grid above Lambda = 1/2 (no edge clusters): the weight g
   * of a core g atan(x / Lh) added to its map, a node density g / Lh at
   * the centre over the horizontal length Lh (graded.c); 0: none.  The
   * incompressible thin layer's: its kernel's own length D, far below Lh,
   * must be resolved over the pressure zone (model_layer.c) */
  double rigid_core;
  /* 1: the branch continued down from a cold start may fold near dry, and
   * another come up from the dry limit (the layer's, doc/model.md sec. 7):
   * a continuation that ends above its target starts near dry, and
   * ehl_compute looks for that second branch (continuation.c) */
  int dry_branches;
} ehl_model;

/** The table of substrate sub, or NULL if there is none. */
const ehl_model *ehl_model_of(ehl_substrate sub);

/** model_layer.c: the layer's table (its instances: create, instance). */
const ehl_model *ehl_model_layer(void);
/** model_layer.c: the layer's large-Lambda law of h0 from its parameters */
double ehl_layer_rigid_h0(const ehl_problem *p, double Lambda);
/** model_layer.c: the layer's contact scale from its parameters (<= 1) */
double ehl_layer_contact_scale(const ehl_problem *p);
/* The rigid cylinder's load with the Reynolds (Swift-Stieber) outlet,
 * K Lambda / h0 for h = h0 + x^2 (doc/model.md sec. 8: K and the rupture
 * X_r = x_r / sqrt(h0) from two quadratures; the tests compute them anew) */
#define EHL_REYNOLDS_K 0.2039570205797237
#define EHL_REYNOLDS_XR 0.4751299200930563

#endif /* EHL_MODEL_H */
