/* cli_study.h -- the study modes of ehl-spectral (--convergence,
 * --boundary-layer): a readable table or one JSON object on stdout, and the
 * rows as CSV in --output (already opened by the caller; committed here).
 * Return the exit status. */
#ifndef EHL_CLI_STUDY_H
#define EHL_CLI_STUDY_H

#include "cli_options.h"
#include "cli_output.h"

int cli_run_convergence(const cli_args *a, const ehl_options *o,
                        cli_profile *csv);
int cli_run_boundary_layer(const cli_args *a, const ehl_options *o,
                           cli_profile *csv);

#endif /* EHL_CLI_STUDY_H */
