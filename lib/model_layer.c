/* model_layer.c -- the elastic layer of thickness D on a rigid base as a
 * substrate of model.h (doc/model.md sec. 7): its kernel (layer.c), its dry
 * contact (layer_dry.c), and the laws between the half-space's and the
 * Winkler coating's that place its nodes and start its solves.
 *
 * An instance is made per (D, nu, base) and kind of grid (graded or not:
 * the graded grid's pressure may be piecewise quadratic) and shared by
 * every solver that asks for it (a family's levels, a sweep's threads):
 * the kernel's tables and the dry contact cost tenths of a second, the
 * same for each. */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "layer.h"
#include "layer_dry.h"
#include "model.h"
#include "solver_impl.h"

/* The incompressible thin layer above Lambda = 1/2 (the graded map's
 * rigid regime): its kernel's length D lies far below the pressure zone's
 * Lh (at D = 1e-3, Lambda = 1e6 the pressure spans |x| ~ 1 to 10 and the
 * tails' map puts 1.8 D to 2.6 D between the nodes there on n = 6400), and
 * c and B converged in their pre-asymptotic range, crossing their limits
 * (c's differences +2.4e-5, -1.5e-6, -9.2e-7 on n = 2048 .. 16384).  A
 * core RIGID_CORE atan(x / Lh) in the map (model.h's rigid_core), five
 * times the tails' density at the centre, puts 43 % of the nodes in |x| <
 * Lh (23 % without) and 56 % in |x| < 3 (31 %), the spacing on n = 6400
 * 1.03 D at x = 0 and 1.37 D at the pressure's peak (1.76 D, 2.6 D
 * without); c then converges monotonically from n = 1600 and at order 2
 * from 3200 (2 D at the centre) on: differences -1.8e-6, -2.5e-6,
 * -7.4e-7, -1.9e-7 on n = 1600 .. 25600, the default run meeting tol on
 * 6400 nodes with bars 2.5 (c) to 22 (E) times its distance to the limit
 * of 12800 and 25600.  The eleven other (D, Lambda) of the 49 it changes
 * (D <= 0.1 at Lambda = 1 .. 1e6) meet tol as before, their bars 2.6 to
 * 3700 times that distance (limits of 4096 .. 16384).  A weight 20 left
 * the tails too few nodes: the domain's part of A's bar, measured on the
 * coarsest level, 1.1e-6 relative whatever n (3.9e-7 with 10, 3.5e-8
 * without); with 5 the case ended at 1.0e-6, just above tol. */
#define RIGID_CORE 10.0

typedef struct {
  ehl_model m; /* the instance's table; m.data is this */
  ehl_layer_kernel *k;
  ehl_layer_dry dry;
  double D, nu, s, alpha; /* s: the Winkler compliance, alpha^3 = 3 pi s/8 */
  ehl_layer_base base;
  int graded;    /* made for the graded grid (the key has it: below) */
  int quadratic; /* its p is piecewise quadratic (below) */
  int refs;
} layer_instance;

int ehl_layer_compliance(double D, double nu, ehl_layer_base base,
                         double *s, double *alpha)
{
  if (!(D > 0) || !isfinite(D) || !(nu >= 0 && nu <= 0.5) ||
      (base != EHL_BASE_BONDED && base != EHL_BASE_SLIP))
    return EHL_EINVAL;
  /* 2 D T'(0) in closed form (layer.h's limits; t-layer checks T's):
   * (1 - 2 nu) D / (1 - nu)^2 bonded, exactly 0 for the incompressible
   * layer, and D slipping */
  *s = base == EHL_BASE_SLIP ? D : (1 - 2 * nu) * D / ((1 - nu) * (1 - nu));
  *alpha = cbrt(3 * M_PI * *s / 8);
  return EHL_SUCCESS;
}

/* the weight of the thin layer's law against the half-space's, from the
 * ratio of the layer's thickness D to the length L it is compared with: 0
 * for D >= L (the half-space's), 1 for D <= L/10 (the thin layer's: the
 * coating's, or the incompressible layer's below), log-linear between (the
 * laws only start the solve and place the nodes) */
static double thin_weight(const layer_instance *li, double L)
{
  double t = -log10(li->D / L);
  return t <= 0 ? 0.0 : t >= 1 ? 1.0 : t;
}

/* The incompressible thin layer (nu = 1/2 bonded: s = 0, delta = (4/3)
 * D^3 p'', no coating): its laws as measured on its own solves (D = 1e-3
 * to 0.1, n = 1600), h0 = 0.26 (Lambda D)^(1/2) near dry (0.245, 0.295,
 * 0.239 at D = 1e-3, 1e-2, 0.1, Lambda = 1e-4; exponent 0.505 in Lambda),
 * edge layers of 0.25 to 0.4 Lambda^(1/2) (the inlet width), and at large
 * Lambda h0 = 0.7 D^(2/3) Lambda^(4/9), the small-deformation balance of
 * delta ~ D^3 Lambda h0^(-5/2) against the load (0.70 at D = 0.01,
 * Lambda = 10; 1.14 against 1.17 at D = 0.1, 100). */
static double incompressible_film(double D, double Lambda)
{
  return 0.26 * sqrt(Lambda * D);
}

static double incompressible_h0(double D, double Lambda)
{
  return 0.7 * pow(D, 2.0 / 3) * pow(Lambda, 4.0 / 9);
}

static double blend(double thin, double thick, double w)
{
  /* the ends exactly (one law alone where it holds) */
  return w <= 0 ? thick : w >= 1 ? thin
                        : exp(w * log(thin) + (1 - w) * log(thick));
}

static double layer_dry_pressure(const ehl_model *m, double x)
{
  const layer_instance *li = m->data;
  if (!li) /* the static table: the half-space's */
    return fabs(x) < 1 ? sqrt(1 - x * x) : 0.0;
  return ehl_layer_dry_pressure(&li->dry, x);
}

/* near dry: 0.7 Lambda^(3/5) (thick), and the coating's 0.7 H^(1/2) in its
 * own units, h = alpha^2 H, Lambda_thin = Lambda s / alpha^5 (doc/model.md
 * sec. 7) */
static double layer_dry_film(const ehl_model *m, double Lambda)
{
  const layer_instance *li = m->data;
  double thick = 0.7 * pow(Lambda, 0.6), thin;
  if (!li)
    return thick;
  thin = li->s > 0 ? 0.7 * li->alpha * li->alpha *
                         sqrt(Lambda * li->s / pow(li->alpha, 5))
                   : incompressible_film(li->D, Lambda);
  return blend(thin, thick, thin_weight(li, li->dry.b));
}

/* the edge layers: Lambda^(2/5) (thick), alpha Lambda_thin^(1/2) (thin) */
static double layer_edge_width(const ehl_model *m, double Lambda)
{
  const layer_instance *li = m->data;
  double thick = pow(Lambda, 0.4), thin;
  if (!li)
    return thick;
  thin = li->s > 0 ? li->alpha * sqrt(Lambda * li->s / pow(li->alpha, 5))
                   : 0.3 * sqrt(Lambda);
  return blend(thin, thick, thin_weight(li, li->dry.b));
}

/* large Lambda: 48^(-1/3) Lambda^(2/3) (thick), alpha^2 (pi/128)^(2/7)
 * Lambda_thin^(4/7) (thin), by the deformed zone's length sqrt(h0); from
 * the layer's parameters alone (the domain is sized from it before any
 * kernel is made) */
double ehl_layer_rigid_h0(const ehl_problem *p, double Lambda)
{
  layer_instance li;
  double thick = pow(48.0, -1.0 / 3) * pow(Lambda, 2.0 / 3), thin;
  li.D = p->thickness;
  li.nu = p->poisson;
  if (ehl_layer_compliance(p->thickness, p->poisson, p->base, &li.s,
                           &li.alpha) != EHL_SUCCESS)
    return thick;
  thin = li.s > 0 ? li.alpha * li.alpha * pow(M_PI / 128, 2.0 / 7) *
                        pow(Lambda * li.s / pow(li.alpha, 5), 4.0 / 7)
                  : incompressible_h0(li.D, Lambda);
  return blend(thin, thick, thin_weight(&li, sqrt(thick)));
}

/* the contact's scale before its dry contact is solved: the coating's
 * alpha, or the incompressible layer's (15 pi D^3 / 2)^(1/5) (layer_dry.c),
 * at most the half-space's 1 */
double ehl_layer_contact_scale(const ehl_problem *p)
{
  double s, alpha;
  if (ehl_layer_compliance(p->thickness, p->poisson, p->base, &s, &alpha) !=
      EHL_SUCCESS)
    return 1.0;
  return fmin(1.0, s > 0 ? alpha : pow(7.5 * M_PI * pow(p->thickness, 3),
                                       0.2));
}

static double layer_rigid_h0(const ehl_model *m, double Lambda)
{
  const layer_instance *li = m->data;
  ehl_problem p;
  if (!li)
    return pow(48.0, -1.0 / 3) * pow(Lambda, 2.0 / 3);
  p.thickness = li->D;
  p.poisson = li->nu;
  p.base = li->base;
  return ehl_layer_rigid_h0(&p, Lambda);
}


static void layer_deflect(struct ehl_solver *s, const double *p,
                          double *delta)
{
  ehl_deflection(s, p, delta);
}

static int layer_influence(const void *data, size_t n, double dx, double *K)
{
  return ehl_layer_influence(((const layer_instance *)data)->k, n, dx, K);
}

static int layer_hat_matrix(const void *data, size_t n, const double *x,
                            double *kmat)
{
  const layer_instance *li = data;
  return li->quadratic ? ehl_layer_quadratic_matrix(li->k, n, x, kmat)
                       : ehl_layer_hat_matrix(li->k, n, x, kmat);
}

static double layer_deflection_at(const void *data, size_t n, const double *x,
                                  const double *p, double xq)
{
  const layer_instance *li = data;
  return li->quadratic
             ? ehl_layer_quadratic_deflection_at(li->k, n, x, p, xq)
             : ehl_layer_deflection_at(li->k, n, x, p, xq);
}

/* ---- the shared instances ------------------------------------------- */

enum { CACHE = 8 };
static layer_instance *cache[CACHE];
static pthread_mutex_t cache_lock = PTHREAD_MUTEX_INITIALIZER;

static void instance_free(layer_instance *li)
{
  if (!li)
    return;
  ehl_layer_dry_free(&li->dry);
  ehl_layer_kernel_free(li->k);
  free(li);
}

static int instance_make(double D, double nu, ehl_layer_base base,
                         int graded, layer_instance **out);

static int layer_create(const ehl_options *o, void **data)
{
  double D = o->problem.thickness, nu = o->problem.poisson;
  ehl_layer_base base = o->problem.base;
  layer_instance *li = NULL;
  /* the graded grid's matrix and the deflection between its nodes may
   * take p piecewise quadratic; the uniform and clustered grids' FFT row
   * is the hats', and so is their deflection between the nodes */
  int rc = EHL_SUCCESS, free_slot = -1,
      graded = o->tuning.grid == EHL_GRID_GRADED;
  pthread_mutex_lock(&cache_lock);
  for (int i = 0; i < CACHE && !li; i++) {
    if (cache[i] && cache[i]->D == D && cache[i]->nu == nu &&
        cache[i]->base == base && cache[i]->graded == graded)
      li = cache[i];
    else if (free_slot < 0 && (!cache[i] || cache[i]->refs == 0))
      free_slot = i;
  }
  if (!li && (rc = instance_make(D, nu, base, graded, &li)) == EHL_SUCCESS &&
      free_slot >= 0) { /* an unused instance makes room */
    instance_free(cache[free_slot]);
    cache[free_slot] = li;
  }
  if (li)
    li->refs++;
  pthread_mutex_unlock(&cache_lock);
  *data = li;
  return rc;
}

static void layer_destroy(void *data)
{
  layer_instance *li = data;
  int cached = 0;
  if (!li)
    return;
  pthread_mutex_lock(&cache_lock);
  li->refs--;
  for (int i = 0; i < CACHE; i++)
    cached |= cache[i] == li;
  if (!cached && li->refs == 0) /* made when the cache was full */
    instance_free(li);
  pthread_mutex_unlock(&cache_lock);
}

static const ehl_model *layer_instance_table(const void *data)
{
  return &((const layer_instance *)data)->m;
}

static const ehl_model layer_table = {
    .substrate = EHL_LAYER,
    .load = M_PI / 2,
    .k_T = 6 * M_PI,
    .k_E = 2 / M_PI,
    .c_dry = 0.5 + M_LN2,
    .contact_halfwidth = 1.0,
    .dry_pressure = layer_dry_pressure,
    .dry_film = layer_dry_film,
    .layer_exponent = 0.4,
    .edge_width = layer_edge_width,
    .contact_exponent = 0.8,
    .rigid_h0 = layer_rigid_h0,
    /* the layer's kernel vanishes beyond a few D (layer.h), and its domain
     * reaches 8 D: the film beyond it is x^2 - c */
    .far_log = 0.0,
    .outlet_constriction = 1,
    .nonlocal = 1,
    .deflect = layer_deflect,
    .create = layer_create,
    .destroy = layer_destroy,
    .instance = layer_instance_table,
    .influence = layer_influence,
    .hat_matrix = layer_hat_matrix,
    .deflection_at = layer_deflection_at,
    .uniform_start = 512,
    .dry_branches = 1,
};

const ehl_model *ehl_model_layer(void) { return &layer_table; }

static int instance_make(double D, double nu, ehl_layer_base base,
                         int graded, layer_instance **out)
{
  layer_instance *li = calloc(1, sizeof *li);
  int rc;
  *out = NULL;
  if (!li)
    return EHL_ENOMEM;
  li->D = D;
  li->nu = nu;
  li->base = base;
  /* the local law's compliance (0 for the incompressible bonded layer,
   * which is no Winkler coating) */
  ehl_layer_compliance(D, nu, base, &li->s, &li->alpha);
  rc = ehl_layer_kernel_create(D, nu, base, &li->k);
  if (rc == EHL_SUCCESS)
    rc = ehl_layer_dry_contact(li->k, D, nu, M_PI / 2, &li->dry);
  if (rc != EHL_SUCCESS) {
    instance_free(li);
    return rc;
  }
  /* a layer thinner than its contact: the kernel's D^3 p'' term (the
   * whole of it at nu = 1/2) turns a piecewise-linear p's kinks into
   * spikes of width D, which converge at order 1 to 3 until h < D, at any
   * nu (nu = 0.49, D = 1e-3: 10 of 49 (D, Lambda) short of tol on 6400
   * nodes; nu = 0.3, D = 1e-3, Lambda = 100: c's bar 0.77 of its error)
   * -- the quadratic's slope jumps are O(h^3) (doc/model.md sec. 7) */
  li->graded = graded;
  li->quadratic = graded && D < li->dry.b;
  li->m = layer_table;
  li->m.data = li;
  li->m.c_dry = li->dry.c;
  li->m.contact_halfwidth = li->dry.b;
  /* the incompressible thin layer: its (4/3) D^3 p'' at the contact's
   * scale b outweighs the Winkler s p, and its length D is the kernel's
   * over the whole pressure zone (RIGID_CORE above) */
  if (li->quadratic && li->s * li->dry.b * li->dry.b <= 4.0 / 3 * D * D * D)
    li->m.rigid_core = RIGID_CORE;
  *out = li;
  return EHL_SUCCESS;
}
