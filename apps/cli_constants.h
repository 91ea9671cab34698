/* cli_constants.h -- ehl-spectral --constants: the constants of the theory,
 * each computed from the program's own solves with an error bar from grid
 * refinement and extrapolation in Lambda (see cli_constants.c and
 * ehl-spectral(1), CONSTANTS).  Returns the exit status. */
#ifndef EHL_CLI_CONSTANTS_H
#define EHL_CLI_CONSTANTS_H

#include "cli_options.h"

int cli_run_constants(const cli_args *a, const ehl_options *o);

#endif /* EHL_CLI_CONSTANTS_H */
