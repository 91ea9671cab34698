/* model.c -- the two substrates as tables of model.h: the half-space
 * (thick, eq. E) and the thin Winkler coating (thin, eq. W).  Their
 * constants were written out at each place that used them; they live here
 * alone now. */
#include <math.h>

#include "ehl_kernel.h"
#include "model.h"
#include "solver_impl.h"

static double hertz_pressure(const ehl_model *m, double x)
{
  (void)m;
  double q = 1 - x * x;
  return q > 0 ? sqrt(q) : 0.0;
}

static double parabolic_pressure(const ehl_model *m, double x)
{
  (void)m;
  double q = 1 - x * x;
  return q > 0 ? q : 0.0;
}

/* the near-dry film, h ~ Lambda^(3/5) (thick) or Lambda^(1/2) (thin), with
 * the prefactor of the continuation's first guess */
static double thick_dry_film(const ehl_model *m, double Lambda)
{
  (void)m;
  return 0.7 * pow(Lambda, 0.6);
}

static double thin_dry_film(const ehl_model *m, double Lambda)
{
  (void)m;
  return 0.7 * sqrt(Lambda);
}

/* the edge layers' width Lambda^layer_exponent (doc/model.md sec. 4) */
static double power_width(const ehl_model *m, double Lambda)
{
  return pow(Lambda, m->layer_exponent);
}

/* h0 of the rigid cylinder over the deformable substrate at large Lambda
 * (README, The model: the limits) */
static double thick_rigid_h0(const ehl_model *m, double Lambda)
{
  (void)m;
  return pow(48.0, -1.0 / 3) * pow(Lambda, 2.0 / 3);
}

static double thin_rigid_h0(const ehl_model *m, double Lambda)
{
  (void)m;
  return pow(M_PI / 128, 2.0 / 7) * pow(Lambda, 4.0 / 7);
}

/* (E): delta = K p, by the cheapest exact product of grid.c */
static void kernel_deflect(struct ehl_solver *s, const double *p,
                           double *delta)
{
  ehl_deflection(s, p, delta);
}

/* the half-space's kernel operations: no parameters */
static int half_space_influence(const void *data, size_t n, double dx,
                                double *K)
{
  (void)data;
  ehl_influence(n, dx, K);
  return EHL_SUCCESS;
}

static int half_space_hat_matrix(const void *data, size_t n, const double *x,
                                 double *kmat)
{
  (void)data;
  return ehl_hat_kernel_matrix(n, x, kmat);
}

static double half_space_deflection_at(const void *data, size_t n,
                                       const double *x, const double *p,
                                       double xq)
{
  (void)data;
  return ehl_hat_deflection_at(n, x, p, xq);
}

/* (W): the coating yields by the pressure itself */
static void winkler_deflect(struct ehl_solver *s, const double *p,
                            double *delta)
{
  for (size_t i = 0; i < s->n; i++)
    delta[i] = -p[i];
}

static const ehl_model half_space = {
    .substrate = EHL_THICK,
    .load = M_PI / 2,
    .k_T = 6 * M_PI,
    .k_E = 2 / M_PI,
    .c_dry = 0.5 + M_LN2,
    .contact_halfwidth = 1.0,
    .dry_pressure = hertz_pressure,
    .dry_film = thick_dry_film,
    .layer_exponent = 0.4,
    .edge_width = power_width,
    .contact_exponent = 0.8,
    .rigid_h0 = thick_rigid_h0,
    .far_log = 1.0,
    .outlet_constriction = 1,
    .nonlocal = 1,
    .deflect = kernel_deflect,
    .influence = half_space_influence,
    .hat_matrix = half_space_hat_matrix,
    .deflection_at = half_space_deflection_at,
    .uniform_start = 512,
};

static const ehl_model winkler_coating = {
    .substrate = EHL_THIN,
    .load = 4.0 / 3,
    .k_T = 16.0,
    .k_E = 0.75,
    .c_dry = 1.0,
    .contact_halfwidth = 1.0,
    .dry_pressure = parabolic_pressure,
    .dry_film = thin_dry_film,
    .layer_exponent = 0.5,
    .edge_width = power_width,
    .contact_exponent = 0.5,
    .rigid_h0 = thin_rigid_h0,
    .far_log = 0.0,
    .outlet_constriction = 0,
    .nonlocal = 0,
    .deflect = winkler_deflect,
    .uniform_start = 256,
};

const ehl_model *ehl_model_of(ehl_substrate sub)
{
  return sub == EHL_THICK   ? &half_space
         : sub == EHL_THIN  ? &winkler_coating
         : sub == EHL_LAYER ? ehl_model_layer()
                            : NULL;
}

/* The torque balance (the model's k_T and k_E): Omega, lambda and D from A,
 * B and E, with each part of their budgets (solver.c and estimate.c). */
void ehl_apply_torque(ehl_result *r, double T)
{
  const ehl_model *m = ehl_model_of(r->substrate);
  double L = r->Lambda, A = r->A.value, B = r->B.value;
  double kT = m ? m->k_T : NAN, kE = m ? m->k_E : NAN;
  double dA = fabs(-1.5 * L / B), dB = fabs(0.5 * L * (3 * A - kT * T) / (B * B));
  r->T = T;
  r->Omega.value = 0.5 * L * (1 - (3 * A - kT * T) / B);
  /* each part of the budget propagates on its own (linearized) */
  r->Omega.error = dA * r->A.error + dB * r->B.error;
  r->Omega.discretization = dA * r->A.discretization + dB * r->B.discretization;
  r->Omega.domain = dA * r->A.domain + dB * r->B.domain;
  r->Omega.solver = dA * r->A.solver + dB * r->B.solver;
  r->lambda = r->Omega;
  r->lambda.value = L - r->Omega.value;
  r->D = r->E;
  r->D.value = kE * r->E.value + T;
  r->D.error *= kE;
  r->D.discretization *= kE;
  r->D.domain *= kE;
  r->D.solver *= kE;
}
