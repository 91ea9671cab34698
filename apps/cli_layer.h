/* cli_layer.h -- --layer-family (cli_layer.c). */
#ifndef EHL_CLI_LAYER_H
#define EHL_CLI_LAYER_H

#include "cli_options.h"
#include "ehl.h"

/** @brief The layer family's table into a->output (exit status). */
int cli_run_layer_family(const cli_args *a, const ehl_options *o);

#endif /* EHL_CLI_LAYER_H */
