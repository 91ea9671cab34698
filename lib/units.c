/* units.c -- the scales of doc/model.md sections 1 and 2: SI values of
 * the dimensional problem to the dimensionless Lambda, lambda, T and back.
 *
 * Thick substrate (elastic half-space):
 *   a = sqrt(2 (1-nu) R L / (pi G)),  p_max = 2 L / (pi a),
 *   Lambda = 6 pi^2 mu G R (v_w + R omega) / ((1-nu) L^2).
 * Thin coating (Winkler), thickness d << a, nu != 1/2:
 *   a = (3 L d R (1-2nu) / (4 G (1-nu)))^(1/3),  p_max = 3 L / (4 a),
 *   Lambda = 32 mu R^2 (v_w + R omega) / (L a^2).
 * Both: h and c in a^2/(2R), x in a, T = torque / (L a), D in L a / R. */
#include <math.h>
#include <stddef.h>

#include "ehl.h"

static int positive(double v)
{
  return v > 0 && isfinite(v);
}

static const char *check(const ehl_si_params *p)
{
  if (p->substrate != EHL_THICK && p->substrate != EHL_THIN &&
      p->substrate != EHL_LAYER)
    return "substrate is none of thick, thin, layer";
  if (!positive(p->radius))
    return "radius must be > 0 and finite";
  if (!positive(p->load))
    return "load must be > 0 and finite";
  if (!positive(p->shear_modulus))
    return "shear modulus must be > 0 and finite";
  if (!(p->poisson > -1 && p->poisson <= 0.5))
    return "Poisson ratio must be in (-1, 1/2]";
  if (!positive(p->viscosity))
    return "viscosity must be > 0 and finite";
  if (p->substrate == EHL_LAYER) {
    if (!(p->poisson >= 0))
      return "Poisson ratio must be in [0, 1/2] for the layer";
    if (!positive(p->thickness))
      return "thickness must be > 0 and finite for the layer";
  }
  if (p->substrate == EHL_THIN) {
    if (p->poisson == 0.5)
      return "Poisson ratio 1/2 (incompressible) has no Winkler response: "
             "the thin coating needs nu < 1/2";
    if (!positive(p->thickness))
      return "thickness must be > 0 and finite for the thin coating";
  }
  return NULL;
}

int ehl_units_scales(const ehl_si_params *p, ehl_scales *s, const char **why)
{
  const char *bad;
  double R, L, G, nu, mu, a, speed;
  ehl_scales out;
  if (!p || !s) {
    if (why)
      *why = "NULL argument";
    return EHL_EINVAL;
  }
  bad = check(p);
  if (why)
    *why = bad ? bad : "";
  if (bad)
    return EHL_EINVAL;
  R = p->radius, L = p->load, G = p->shear_modulus, nu = p->poisson;
  mu = p->viscosity;
  if (p->substrate == EHL_THICK || p->substrate == EHL_LAYER) {
    /* the layer in the half-space's scales of its own G and nu, D = d/a */
    a = sqrt(2 * (1 - nu) * R * L / (M_PI * G));
    out.p_max = 2 * L / (M_PI * a);
    speed = (1 - nu) * L * L / (6 * M_PI * M_PI * mu * G * R);
    out.thickness_ratio = p->substrate == EHL_LAYER ? p->thickness / a : 0;
  } else {
    a = cbrt(3 * L * p->thickness * R * (1 - 2 * nu) / (4 * G * (1 - nu)));
    out.p_max = 3 * L / (4 * a);
    speed = L * a * a / (32 * mu * R * R);
    out.thickness_ratio = p->thickness / a;
  }
  out.a = a;
  out.film = a * a / (2 * R);
  out.speed = speed;
  out.rotation = speed / R;
  out.torque = L * a;
  out.force = L * a / R;
  /* a scale that over- or underflowed is not a usable problem */
  if (!positive(out.a) || !positive(out.p_max) || !positive(out.film) ||
      !positive(out.speed) || !positive(out.rotation) ||
      !positive(out.torque) || !positive(out.force)) {
    if (why)
      *why = "the scales overflow or underflow a double";
    return EHL_EINVAL;
  }
  *s = out;
  return EHL_SUCCESS;
}

static double scale_of(const ehl_scales *s, ehl_unit unit)
{
  switch (unit) {
  case EHL_UNIT_LENGTH: return s->a;
  case EHL_UNIT_FILM: return s->film;
  case EHL_UNIT_PRESSURE: return s->p_max;
  case EHL_UNIT_SPEED: return s->speed;
  case EHL_UNIT_ROTATION: return s->rotation;
  case EHL_UNIT_TORQUE: return s->torque;
  case EHL_UNIT_FORCE: return s->force;
  }
  return NAN;
}

double ehl_units_to_si(const ehl_scales *s, ehl_unit unit, double value)
{
  return s ? value * scale_of(s, unit) : NAN;
}

double ehl_units_from_si(const ehl_scales *s, ehl_unit unit, double value)
{
  return s ? value / scale_of(s, unit) : NAN;
}
