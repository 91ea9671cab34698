/* layer_family.c -- the elastic layer's two limits as solutions in its own
 * units (doc/model.md sec. 7): the Winkler coating through the reduction
 * x = alpha X, h = alpha^2 H, c = alpha^2 C, p = (alpha^2 / s) P, alpha^3 =
 * 3 pi s / 8, Lambda_thin = Lambda s / alpha^5, which a thin layer
 * approaches; and the half-space, which a thick one approaches (in h, p, A,
 * B, E, not c).  A driver: ehl_compute() on the limit's own substrate. */
#include <math.h>
#include <string.h>

#include "solver_impl.h"

/* q -> scale q, value and every part of its budget */
static void scale_estimate(ehl_estimate *q, double scale)
{
  double a = fabs(scale);
  q->value *= scale;
  q->error *= a;
  q->discretization *= a;
  q->domain *= a;
  q->solver *= a;
}

int ehl_layer_winkler_limit(const ehl_options *opts, double Lambda, double T,
                            ehl_result *res)
{
  ehl_options o;
  double s, alpha, a2, p_scale, AB;
  int rc;
  if (!opts || !res || !ehl_inputs_valid(Lambda, T))
    return EHL_EINVAL;
  rc = ehl_layer_compliance(opts->problem.thickness, opts->problem.poisson,
                            opts->problem.base, &s, &alpha);
  if (rc != EHL_SUCCESS || !(s > 0)) /* nu = 1/2 bonded: no coating */
    return EHL_EINVAL;
  o = *opts;
  o.problem.substrate = EHL_THIN;
  o.problem.x_min = o.problem.x_max = 0.0; /* the coating's own domain */
  rc = ehl_compute(&o, Lambda * s / pow(alpha, 5), 0.0, res);
  a2 = alpha * alpha;
  p_scale = a2 / s;
  AB = a2 * a2 / s;
  scale_estimate(&res->c, a2);
  scale_estimate(&res->h_min, a2);
  scale_estimate(&res->h0, a2);
  scale_estimate(&res->x_h_min, alpha);
  scale_estimate(&res->x_p_max, alpha);
  scale_estimate(&res->inlet_width, alpha);
  scale_estimate(&res->p_max, p_scale);
  scale_estimate(&res->A, AB);
  scale_estimate(&res->B, AB);
  scale_estimate(&res->E, AB); /* Int x p dx: alpha (alpha^2 / s) alpha */
  res->x_min *= alpha;
  res->x_max *= alpha;
  res->dx_min *= alpha;
  res->Lambda = Lambda;
  res->substrate = EHL_LAYER; /* the torque balance in the layer's units */
  res->thickness = opts->problem.thickness;
  res->poisson = opts->problem.poisson;
  res->base = opts->problem.base;
  res->contact_halfwidth = alpha;
  ehl_apply_torque(res, T);
  return rc;
}
