#!/bin/sh
# Build the audit's reference driver against the build tree's static
# library (run from the top of a configured and built tree).
set -e
cc -O2 -Wall -Wextra -Iinclude -o tests/audit/ref tests/audit/ref.c \
  lib/.libs/libehl.a $(pkg-config --libs-only-L openblas 2>/dev/null) \
  -L/usr/lib/x86_64-linux-gnu/openblas-pthread/ \
  -lsundials_kinsol -lsundials_sunlinsolspfgmr -lsundials_sunlinsolspgmr \
  -lsundials_nvecserial -llapacke -lopenblas -lgsl -lfftw3 -lm -pthread
