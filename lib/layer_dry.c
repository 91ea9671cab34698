/* PLACEHOLDER: Hertz for D >= 1, Winkler below (development only). */
#include <math.h>
#include <stdlib.h>
#include "layer_dry.h"
int ehl_layer_dry_contact(const ehl_layer_kernel *k, double D, double nu,
                          double load, ehl_layer_dry *out)
{
  double s = (1 - 2 * nu) * D / ((1 - nu) * (1 - nu));
  double a = cbrt(3 * M_PI * s / 8);
  (void)k; (void)load;
  out->m = 0; out->x = out->p = NULL;
  if (D >= 1 || nu >= 0.5 || a >= 1) {
    enum { M = 401 };
    double x[M], p[M];
    for (int i = 0; i < M; i++) { x[i] = -1 + 2.0 * i / (M - 1); p[i] = sqrt(fmax(0, 1 - x[i] * x[i])); }
    out->b = 1; out->c = -ehl_layer_deflection_at(k, M, x, p, 0.0);
  }
  else { out->b = a; out->c = a * a; }
  out->m = (size_t)(s * 1e6); /* abuse: stores s for the pressure */
  out->x = malloc(sizeof(double)); out->x[0] = s;
  return 0;
}
double ehl_layer_dry_pressure(const ehl_layer_dry *d, double x)
{
  double q = d->b * d->b - x * x;
  if (q <= 0) return 0;
  return d->b == 1 ? sqrt(q) : q / d->x[0];
}
void ehl_layer_dry_free(ehl_layer_dry *d) { free(d->x); d->x = NULL; }
