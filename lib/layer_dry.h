/* layer_dry.h -- PLACEHOLDER for development (replaced by the real dry
 * contact of the layer). */
#ifndef EHL_LAYER_DRY_H
#define EHL_LAYER_DRY_H
#include <stddef.h>
#include "layer.h"
typedef struct {
  double b, c;
  size_t m;
  double *x, *p;
} ehl_layer_dry;
int ehl_layer_dry_contact(const ehl_layer_kernel *k, double D, double nu,
                          double load, ehl_layer_dry *out);
double ehl_layer_dry_pressure(const ehl_layer_dry *d, double x);
void ehl_layer_dry_free(ehl_layer_dry *d);
#endif
