# Makefile.am -- the one (non-recursive) Makefile of ehl-spectral.
#
#   make                 libehl, ehl-spectral
#   make check           TAP tests (tests/t-*, tests/*.sh, tests/*.test)
#   make bench           build and run apps/bench-* (EXTRA_PROGRAMS)
#   make check-valgrind  the check_PROGRAMS under valgrind
#   make distcheck       release tarball, built and tested out of tree

ACLOCAL_AMFLAGS = -I m4

AM_CPPFLAGS = -I$(top_srcdir)/include -I$(top_builddir)/include -I$(top_srcdir)/lib \
	$(FFTW3_CFLAGS) $(GSL_CFLAGS) $(LAPACKE_CFLAGS) $(BLAS_CFLAGS) $(SUNDIALS_CFLAGS)
AM_CFLAGS = -Wall -Wextra $(PTHREAD_CFLAGS) $(SIMD_CFLAGS)

# Everything libehl links against, in dependency order.
EHL_DEPS_LIBS = $(SUNDIALS_LIBS) $(LAPACKE_LIBS) $(BLAS_LIBS) $(GSL_LIBS) \
	$(FFTW3_LIBS) $(PTHREAD_LIBS) $(LIBM)

# Programs (CLI, benchmarks, tests) link the library plus its dependencies:
# Debian's libtool does not pass a .la file's dependency_libs on, and a test
# may call FFTW, GSL or LAPACKE directly.
LDADD = lib/libehl.la $(EHL_DEPS_LIBS)

CLEANFILES =
EXTRA_DIST = README.md bootstrap .ci/run .ci/deps lib/README
# the saved references of tests/cli-golden.sh
EXTRA_DIST += tests/golden/sliding-0.01.args tests/golden/sliding-0.01.json \
	tests/golden/thick-100.args tests/golden/thick-100.json \
	tests/golden/thick-1e-2.args tests/golden/thick-1e-2.json \
	tests/golden/thin-1.args tests/golden/thin-1.json \
	tests/golden/uniform-1e-3.args tests/golden/uniform-1e-3.json

# ---------------------------------------------------------------- library

lib_LTLIBRARIES = lib/libehl.la
lib_libehl_la_SOURCES = \
	lib/status.c \
	lib/influence.c \
	lib/model.c \
	lib/convolution.c \
	lib/reynolds.c \
	lib/grid.c \
	lib/graded.c \
	lib/precond.c lib/coarse.c lib/hodlr.c lib/hodlr_jacobian.c \
	lib/dense.c \
	lib/sweep.c \
	lib/parallel.c \
	lib/layer.c lib/layer_dry.c lib/model_layer.c lib/layer_family.c \
	lib/guess.c \
	lib/solver.c \
	lib/continuation.c \
	lib/estimate.c lib/budget.c \
	lib/inspect.c \
	lib/study.c \
	lib/units.c \
	lib/coupling.c \
	lib/constants.c
noinst_HEADERS = lib/hodlr.h lib/layer.h lib/layer_dry.h lib/model.h lib/solver_impl.h lib/jacobian.h tests/tap.h tests/jv_check.h
lib_libehl_la_LIBADD = $(EHL_DEPS_LIBS)
# -version-info: see the table and the update rule in configure.ac.
lib_libehl_la_LDFLAGS = -version-info $(EHL_LT_VERSION) -no-undefined $(EHL_LIB_LDFLAGS)

include_HEADERS = include/ehl.h include/ehl_kernel.h
nodist_include_HEADERS = include/ehl_version.h

pkgconfig_DATA = ehl.pc

# ehl.pc is written by make, not configure, and on every make: the
# directories it names are those of this make ("make install prefix=DIR"
# after configuring for /usr/local gives an ehl.pc naming DIR)
ehl.pc: $(srcdir)/ehl.pc.in FORCE
	$(AM_V_GEN)sed -e 's|@prefix[@]|$(prefix)|g' \
	  -e 's|@exec_prefix[@]|$(exec_prefix)|g' \
	  -e 's|@libdir[@]|$(libdir)|g' \
	  -e 's|@includedir[@]|$(includedir)|g' \
	  -e 's|@PACKAGE_VERSION[@]|$(PACKAGE_VERSION)|g' \
	  -e 's|@BLAS_PC_REQUIRES[@]|$(BLAS_PC_REQUIRES)|g' \
	  -e 's|@BLAS_PC_LIBS[@]|$(BLAS_PC_LIBS)|g' \
	  -e 's|@SUNDIALS_LIBS[@]|$(SUNDIALS_LIBS)|g' \
	  -e 's|@PTHREAD_LIBS[@]|$(PTHREAD_LIBS)|g' \
	  -e 's|@LIBM[@]|$(LIBM)|g' \
	  $(srcdir)/ehl.pc.in > $@.tmp && mv $@.tmp $@
FORCE:
.PHONY: FORCE
CLEANFILES += ehl.pc ehl.pc.tmp
EXTRA_DIST += ehl.pc.in

# ---------------------------------------------------------------- programs

bin_PROGRAMS = apps/ehl-spectral
apps_ehl_spectral_SOURCES = \
	apps/ehl-spectral.c \
	apps/cli_options.c apps/cli_options.h \
	apps/cli_output.c apps/cli_output.h \
	apps/cli_study.c apps/cli_study.h \
	apps/cli_coupling.c apps/cli_coupling.h \
	apps/cli_layer.c apps/cli_layer.h \
	apps/cli_sweepfile.c apps/cli_sweepfile.h \
	apps/cli_curves.c apps/cli_curves.h \
	apps/cli_constants.c apps/cli_constants.h \
	apps/blas_threads.h
# libehl linked in statically: in the build tree the program is then the
# binary itself, not libtool's wrapper script (which took 50 to 60 ms of
# every call, half of a thin solve), and an install under any prefix runs
# without finding libehl.so (the shared library is installed for programs
# of users all the same)
apps_ehl_spectral_LDFLAGS = -static-libtool-libs
dist_man_MANS = apps/ehl-spectral.1

# Benchmarks: not built by "make" or "make check"; "make bench" builds and
# runs them.  Pass arguments with BENCH_FLAGS="...".
EXTRA_PROGRAMS = apps/bench-conv apps/bench-solver apps/bench-thin \
	apps/bench-graded
# the benchmarks see the public headers alone: what they time is what a
# user of the library can call
BENCH_CPPFLAGS = -I$(top_srcdir)/include -I$(top_builddir)/include \
	$(FFTW3_CFLAGS) $(GSL_CFLAGS) $(LAPACKE_CFLAGS) $(BLAS_CFLAGS) $(SUNDIALS_CFLAGS)
apps_bench_conv_CPPFLAGS = $(BENCH_CPPFLAGS)
apps_bench_graded_CPPFLAGS = $(BENCH_CPPFLAGS)
apps_bench_solver_CPPFLAGS = $(BENCH_CPPFLAGS)
apps_bench_thin_CPPFLAGS = $(BENCH_CPPFLAGS)
apps_ehl_bench_CPPFLAGS = $(BENCH_CPPFLAGS)
apps_bench_conv_SOURCES = apps/bench-conv.c
# the graded grid against its targets; writes doc/performance-graded.md
apps_bench_graded_SOURCES = apps/bench-graded.c \
	apps/bench_util.c apps/bench_util.h apps/blas_threads.h \
	apps/bench_table.c apps/bench_table.h
apps_bench_solver_SOURCES = apps/bench-solver.c
apps_bench_thin_SOURCES = apps/bench-thin.c
CLEANFILES += $(EXTRA_PROGRAMS)
BENCH_FLAGS =

# ehl-bench: work-precision against the dense baseline, scaling, sweeps;
# it writes the report doc/performance.md (with the work-precision plot if
# configure found gnuplot) and its tables as CSV in $(BENCH_OUT).
EXTRA_PROGRAMS += apps/ehl-bench
apps_ehl_bench_SOURCES = apps/ehl-bench.c \
	apps/bench_util.c apps/bench_util.h apps/blas_threads.h \
	apps/bench_table.c apps/bench_table.h
BENCH_OUT = bench-out
BENCH_PLOT =
if HAVE_GNUPLOT
BENCH_PLOT += --plot $(srcdir)/doc/work-precision.png --gnuplot '$(GNUPLOT)'
endif
EXTRA_DIST += doc/performance.md doc/performance-graded.md doc/work-precision.png

# The manual of the model and its figures: shipped and installed
dist_doc_DATA = doc/model.md
docfiguresdir = $(docdir)/figures
dist_docfigures_DATA = doc/figures/AB-thick.png doc/figures/c-thick.png \
  doc/figures/omega-thick.png doc/figures/profiles-thick.png \
  doc/figures/thin.png doc/figures/torque-thick.png \
  doc/figures/layer-family.png

bench: $(EXTRA_PROGRAMS)
	@for b in $(EXTRA_PROGRAMS); do \
	  test $$b = apps/ehl-bench && continue; \
	  test $$b = apps/bench-graded && continue; \
	  echo "# ---- $$b $(BENCH_FLAGS)"; \
	  ./$$b $(BENCH_FLAGS) || exit 1; \
	done
	@echo "# ---- apps/bench-graded $(BENCH_FLAGS)"
	@mkdir -p $(srcdir)/doc
	./apps/bench-graded $(BENCH_FLAGS) --markdown $(srcdir)/doc/performance-graded.md
	@echo "# ---- apps/ehl-bench $(BENCH_FLAGS)"
	@mkdir -p $(BENCH_OUT) $(srcdir)/doc
	./apps/ehl-bench $(BENCH_FLAGS) --csv $(BENCH_OUT) \
	  --markdown $(srcdir)/doc/performance.md $(BENCH_PLOT)
	@echo "# ---- doc/check-timings.sh: the README's quoted times, measured again"
	$(SHELL) $(srcdir)/doc/check-timings.sh ./apps/ehl-spectral$(EXEEXT) \
	  $(srcdir)/README.md

# make figures: the figures of doc/model.md section 5, drawn by
# doc/figures.sh into doc/figures/*.png from the program's own output (data
# files in $(FIG_OUT); about 45 s).  Needs gnuplot (configure).
FIG_OUT = figures-data
EXTRA_DIST += doc/figures.sh doc/check-timings.sh
figures: apps/ehl-spectral$(EXEEXT)
if HAVE_GNUPLOT
	$(SHELL) $(srcdir)/doc/figures.sh ./apps/ehl-spectral$(EXEEXT) '$(GNUPLOT)' \
	  $(FIG_OUT) $(srcdir)/doc/figures
else
	@echo "figures: gnuplot not found by configure; no figures drawn"
endif
clean-local: clean-local-figures
clean-local-figures:
	-rm -rf $(FIG_OUT)
.PHONY: figures clean-local-figures

# ---------------------------------------------------------------- tests

check_PROGRAMS = \
	tests/t-convolution \
	tests/t-reynolds \
	tests/t-solver \
	tests/t-limits \
	tests/t-thin \
	tests/t-study \
	tests/t-grid \
	tests/t-graded \
	tests/t-layer \
	tests/t-layer-solve \
	tests/t-layer-dry \
	tests/t-estimate \
	tests/t-coverage \
	tests/t-coarse \
	tests/t-dense \
	tests/t-sweep \
	tests/t-api \
	tests/t-threads \
	tests/t-stress \
	tests/t-coupling \
	tests/t-interp-bars \
	tests/t-constants \
	tests/t-json \
	tests/t-hodlr \
	tests/t-cavitation \
	tests/fuzz/replay-cli \
	tests/fuzz/replay-sweep
tests_t_convolution_SOURCES = tests/t-convolution.c
tests_t_reynolds_SOURCES = tests/t-reynolds.c
tests_t_study_SOURCES = tests/t-study.c
tests_t_solver_SOURCES = tests/t-solver.c
tests_t_limits_SOURCES = tests/t-limits.c
tests_t_thin_SOURCES = tests/t-thin.c
tests_t_dense_SOURCES = tests/t-dense.c
# Issue 3: the clustered grid and its exact remap to the FFT grid.
tests_t_grid_SOURCES = tests/t-grid.c
# EHL_GRID_GRADED: hat integrals and kernel matrix against quadrature and
# influence.c, dry Hertz order, nested nodes, solves through ehl_compute.
tests_t_graded_SOURCES = tests/t-graded.c
# The HODLR factorization and the graded grid's preconditioner built on it.
tests_t_hodlr_SOURCES = tests/t-hodlr.c
# Issue 19: the Reynolds outlet's rigid limit, complementarity, continuity
# and grid convergence.
tests_t_cavitation_SOURCES = tests/t-cavitation.c
# The error bars: the four-grid rule in closed form and against 8x finer grids.
tests_t_estimate_SOURCES = tests/t-estimate.c
tests_t_coverage_SOURCES = tests/t-coverage.c
# Issue 6: the two-level preconditioner (Galerkin property, iterations).
tests_t_coarse_SOURCES = tests/t-coarse.c
tests_t_sweep_SOURCES = tests/t-sweep.c
# Issue 5 (coupling): units, the sliding-speed form, table interpolation.
tests_t_coupling_SOURCES = tests/t-coupling.c
# The bars of a table's interpolation (--torque-curves) cover its error.
tests_t_interp_bars_SOURCES = tests/t-interp-bars.c
# --constants: extrapolation, the zero of c, the back-spin torque bound.
tests_t_constants_SOURCES = tests/t-constants.c
# Every JSON mode of the CLI parses, with quotes, backslashes and control
# characters in the strings it echoes (a strict parser of its own).
tests_t_json_SOURCES = tests/t-json.c
# Issue 7 (reliability): bad API input, threads, random stress, and the
# replay of the CLI parser's fuzzing corpus (no libFuzzer needed).
tests_t_api_SOURCES = tests/t-api.c
tests_t_threads_SOURCES = tests/t-threads.c
tests_t_layer_SOURCES = tests/t-layer.c
tests_t_layer_solve_SOURCES = tests/t-layer-solve.c
# The layer's dry contact against Hertz, Winkler and the incompressible
# thin layer; admissibility and the load.
tests_t_layer_dry_SOURCES = tests/t-layer-dry.c
tests_t_stress_SOURCES = tests/t-stress.c
tests_fuzz_replay_cli_SOURCES = tests/fuzz/replay.c tests/fuzz/fuzz-cli.c \
	apps/cli_options.c apps/cli_options.h
tests_fuzz_replay_cli_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/apps \
	-DREPLAY_NAME='"cli"' -DREPLAY_ENTRY='"cli_parse"'
tests_fuzz_replay_cli_LDADD = $(LIBM)
# The sweep file reader's corpus (fuzz-sweep.c links the reader and the
# curves as the program does).
tests_fuzz_replay_sweep_SOURCES = tests/fuzz/replay.c \
	tests/fuzz/fuzz-sweep.c apps/cli_options.c apps/cli_options.h \
	apps/cli_output.c apps/cli_output.h \
	apps/cli_sweepfile.c apps/cli_sweepfile.h \
	apps/cli_curves.c apps/cli_curves.h
tests_fuzz_replay_sweep_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/apps \
	-DREPLAY_NAME='"sweep"' -DREPLAY_ENTRY='"read_sweep"'

dist_check_SCRIPTS = \
	tests/cli-bad-input.sh \
	tests/cli-output.sh \
	tests/cli-coupling.sh \
	tests/cli-repro.sh \
	tests/cli-golden.sh \
	tests/cli-layer.sh \
	tests/cli-cavitation.sh \
	tests/readme-example.sh \
	tests/pkgconfig.test

TESTS = $(check_PROGRAMS) $(dist_check_SCRIPTS)
TEST_EXTENSIONS = .sh .test

# Test programs and tests/*.sh speak TAP.  tests/*.test use the plain
# Automake driver (exit 0 pass, 77 skip, 99 hard error, else fail).
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
SH_LOG_DRIVER = $(LOG_DRIVER)
SH_LOG_COMPILER = $(SHELL)
TEST_LOG_COMPILER = $(SHELL)

# Tests run in $(top_builddir) and must write only below it.
AM_TESTS_ENVIRONMENT = \
	EHL_SPECTRAL='$(abs_top_builddir)/apps/ehl-spectral$(EXEEXT)'; export EHL_SPECTRAL; \
	top_srcdir='$(top_srcdir)'; export top_srcdir; \
	top_builddir='$(top_builddir)'; export top_builddir; \
	abs_top_srcdir='$(abs_top_srcdir)'; export abs_top_srcdir; \
	abs_top_builddir='$(abs_top_builddir)'; export abs_top_builddir; \
	PACKAGE_VERSION='$(PACKAGE_VERSION)'; export PACKAGE_VERSION; \
	PKG_CONFIG='$(PKG_CONFIG)'; export PKG_CONFIG; \
	CC='$(CC)'; export CC; \
	CFLAGS='$(CFLAGS)'; export CFLAGS; \
	LDFLAGS='$(LDFLAGS)'; export LDFLAGS; \
	LIBTOOL='$(LIBTOOL)'; export LIBTOOL; \
	OPENBLAS_NUM_THREADS=$${OPENBLAS_NUM_THREADS-1}; export OPENBLAS_NUM_THREADS;
if HAVE_GNUPLOT
AM_TESTS_ENVIRONMENT += GNUPLOT='$(GNUPLOT)'; export GNUPLOT;
endif

# Golden files and other data read by the tests: add them to EXTRA_DIST
# (paths relative to top_srcdir; read them as $$top_srcdir/tests/...).
EXTRA_DIST += tests/cli-lib.sh

clean-local: clean-local-tests
clean-local-tests:
	-rm -rf tests/pkgconfig.tmp tests/json.tmp
	-rm -f tests/*.vg.log

# ---------------------------------------------------------------- valgrind

VALGRIND_FLAGS = --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite \
	--track-origins=yes --quiet

check-valgrind: $(check_PROGRAMS)
if HAVE_VALGRIND
	@fail=0; \
	OPENBLAS_NUM_THREADS=1; export OPENBLAS_NUM_THREADS; \
	top_srcdir='$(top_srcdir)'; export top_srcdir; \
	EHL_STRESS_CASES=$${EHL_STRESS_CASES-12}; export EHL_STRESS_CASES; \
	EHL_STRESS_SLOW=$${EHL_STRESS_SLOW-600}; export EHL_STRESS_SLOW; \
	EHL_STRESS_HANG=$${EHL_STRESS_HANG-1800}; export EHL_STRESS_HANG; \
	for t in $(check_PROGRAMS); do \
	  if $(LIBTOOL) --mode=execute $(VALGRIND) $(VALGRIND_FLAGS) ./$$t \
	       >$$t.vg.log 2>&1; then \
	    echo "PASS: $$t (valgrind)"; \
	  else \
	    echo "FAIL: $$t (valgrind; see $$t.vg.log)"; fail=1; \
	  fi; \
	done; \
	test $$fail -eq 0
else
	@echo "check-valgrind: valgrind not found by configure" >&2; exit 1
endif

# ---------------------------------------------------------------- stress, fuzz
# (issue 7; neither is part of make check)
#
# make check-stress    tests/t-stress with STRESS_CASES random cases (a few
#                      minutes), with the coverage figures of t-coverage
#                      over its ehl_compute results (each against a solve
#                      on 4n and a 4x domain); make check runs its short
#                      default (150) without them.
# make fuzz            build the libFuzzer target tests/fuzz/fuzz-cli.c with
#                      FUZZ_CC (clang; Debian: libclang-rt-14-dev) and run
#                      it for FUZZ_SECONDS on a copy of the seed corpus in
#                      tests/fuzz/corpus-cli.run.  A crash is saved in
#                      tests/fuzz/crashes-cli.run/: copy it to
#                      tests/fuzz/crashes-cli/ to keep it as a regression
#                      test (tests/fuzz/replay-cli replays it in make check),
#                      and new corpus entries worth keeping to corpus-cli/.
#                      Then the same for the sweep file reader,
#                      tests/fuzz/fuzz-sweep.c (corpus-sweep, crashes-sweep,
#                      replay-sweep; it links libehl, compiled here with
#                      FUZZ_CC).  make fuzz-cli, make fuzz-sweep: one only.

STRESS_CASES = 2000
STRESS_SEED = 20240607
check-stress: tests/t-stress$(EXEEXT)
	OPENBLAS_NUM_THREADS=1 EHL_STRESS_CASES=$(STRESS_CASES) \
	  EHL_STRESS_SEED=$(STRESS_SEED) EHL_STRESS_COVERAGE=1 \
	  ./tests/t-stress$(EXEEXT)

FUZZ_CC = clang
FUZZ_CFLAGS = -g -O1 -fsanitize=fuzzer,address,undefined \
	-fno-sanitize-recover=undefined -fno-omit-frame-pointer
FUZZ_SECONDS = 60
FUZZ_FLAGS = -close_fd_mask=2 -max_len=512
FUZZ_SWEEP_FLAGS = -close_fd_mask=2 -max_len=4096
EXTRA_DIST += tests/fuzz/corpus-cli tests/fuzz/crashes-cli \
	tests/fuzz/corpus-sweep tests/fuzz/crashes-sweep

tests/fuzz/fuzz-cli-bin: $(top_srcdir)/tests/fuzz/fuzz-cli.c \
	  $(top_srcdir)/apps/cli_options.c $(top_srcdir)/apps/cli_options.h \
	  $(top_srcdir)/include/ehl.h
	@$(MKDIR_P) tests/fuzz
	$(FUZZ_CC) $(FUZZ_CFLAGS) -I$(top_srcdir)/include -I$(top_builddir)/include \
	  -I$(top_srcdir)/apps $(top_srcdir)/tests/fuzz/fuzz-cli.c \
	  $(top_srcdir)/apps/cli_options.c -lm -o $@

# libehl's sources and the CLI's, all instrumented: no libtool, no -lehl.
tests/fuzz/fuzz-sweep-bin: $(top_srcdir)/tests/fuzz/fuzz-sweep.c \
	  $(top_srcdir)/apps/cli_sweepfile.c $(top_srcdir)/apps/cli_sweepfile.h \
	  $(top_srcdir)/apps/cli_curves.c $(top_srcdir)/apps/cli_curves.h \
	  $(top_srcdir)/apps/cli_options.c $(top_srcdir)/apps/cli_output.c \
	  $(top_srcdir)/include/ehl.h lib/libehl.la
	@$(MKDIR_P) tests/fuzz
	srcs=; for s in $(lib_libehl_la_SOURCES); do \
	  srcs="$$srcs $(top_srcdir)/$$s"; done; \
	$(FUZZ_CC) $(FUZZ_CFLAGS) $(DEFS) $(DEFAULT_INCLUDES) $(AM_CPPFLAGS) \
	  -I$(top_srcdir)/apps $(top_srcdir)/tests/fuzz/fuzz-sweep.c \
	  $(top_srcdir)/apps/cli_sweepfile.c $(top_srcdir)/apps/cli_curves.c \
	  $(top_srcdir)/apps/cli_options.c $(top_srcdir)/apps/cli_output.c \
	  $$srcs $(EHL_DEPS_LIBS) -o $@

fuzz: tests/fuzz/fuzz-cli-bin tests/fuzz/fuzz-sweep-bin
	@$(MAKE) $(AM_MAKEFLAGS) fuzz-cli
	@$(MAKE) $(AM_MAKEFLAGS) fuzz-sweep

fuzz-cli: tests/fuzz/fuzz-cli-bin
	rm -rf tests/fuzz/corpus-cli.run
	$(MKDIR_P) tests/fuzz/corpus-cli.run tests/fuzz/crashes-cli.run
	cp $(top_srcdir)/tests/fuzz/corpus-cli/* tests/fuzz/corpus-cli.run/
	./tests/fuzz/fuzz-cli-bin -max_total_time=$(FUZZ_SECONDS) $(FUZZ_FLAGS) \
	  -artifact_prefix=tests/fuzz/crashes-cli.run/ tests/fuzz/corpus-cli.run

fuzz-sweep: tests/fuzz/fuzz-sweep-bin
	rm -rf tests/fuzz/corpus-sweep.run
	$(MKDIR_P) tests/fuzz/corpus-sweep.run tests/fuzz/crashes-sweep.run
	cp $(top_srcdir)/tests/fuzz/corpus-sweep/* tests/fuzz/corpus-sweep.run/
	./tests/fuzz/fuzz-sweep-bin -max_total_time=$(FUZZ_SECONDS) \
	  $(FUZZ_SWEEP_FLAGS) -artifact_prefix=tests/fuzz/crashes-sweep.run/ \
	  tests/fuzz/corpus-sweep.run

clean-local: clean-local-fuzz
clean-local-fuzz:
	-rm -rf tests/fuzz/corpus-cli.run tests/fuzz/crashes-cli.run
	-rm -rf tests/fuzz/corpus-sweep.run tests/fuzz/crashes-sweep.run
	-rm -f tests/fuzz/fuzz-cli-bin tests/fuzz/fuzz-sweep-bin tests/fuzz/*.vg.log

.PHONY: bench check-valgrind clean-local-tests check-stress fuzz fuzz-cli \
	fuzz-sweep clean-local-fuzz
