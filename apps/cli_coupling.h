/* cli_coupling.h -- the rotation-translation modes of ehl-spectral (issue
 * 5): --sliding (every state at a sliding speed and torque), the physical
 * units (--radius ... --speed), --sweep (a table with error bars, written
 * row by row, resumable) and --torque-curves (Omega-lambda curves from a
 * table, by interpolation).  Each returns the exit status. */
#ifndef EHL_CLI_COUPLING_H
#define EHL_CLI_COUPLING_H

#include "cli_options.h"

int cli_run_sliding(const cli_args *a, const ehl_options *o);
int cli_run_sweep(const cli_args *a, const ehl_options *o);
int cli_run_curves(const cli_args *a, const ehl_options *o);

#endif /* EHL_CLI_COUPLING_H */
