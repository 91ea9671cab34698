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
AM_CFLAGS = -Wall -Wextra $(PTHREAD_CFLAGS)

# Everything libehl links against, in dependency order.
EHL_DEPS_LIBS = $(SUNDIALS_LIBS) $(LAPACKE_LIBS) $(BLAS_LIBS) $(GSL_LIBS) \
	$(FFTW3_LIBS) $(PTHREAD_LIBS) $(LIBM)

# Programs (CLI, benchmarks, tests) link the library plus its dependencies:
# Debian's libtool does not pass a .la file's dependency_libs on, and a test
# may call FFTW, GSL or LAPACKE directly.
LDADD = lib/libehl.la $(EHL_DEPS_LIBS)

CLEANFILES =
EXTRA_DIST = README.md bootstrap .ci/run .ci/deps

# ---------------------------------------------------------------- library

lib_LTLIBRARIES = lib/libehl.la
lib_libehl_la_SOURCES = \
	lib/status.c \
	lib/influence.c \
	lib/convolution.c \
	lib/reynolds.c \
	lib/precond.c \
	lib/solver.c \
	lib/continuation.c \
	lib/estimate.c \
	lib/study.c
noinst_HEADERS = lib/kernel.h lib/solver_impl.h tests/tap.h
lib_libehl_la_LIBADD = $(EHL_DEPS_LIBS)
# -version-info: see the table and the update rule in configure.ac.
lib_libehl_la_LDFLAGS = -version-info $(EHL_LT_VERSION) -no-undefined $(EHL_LIB_LDFLAGS)

include_HEADERS = include/ehl.h
nodist_include_HEADERS = include/ehl_version.h

pkgconfig_DATA = ehl.pc

# ---------------------------------------------------------------- programs

bin_PROGRAMS = apps/ehl-spectral
apps_ehl_spectral_SOURCES = \
	apps/ehl-spectral.c \
	apps/cli_options.c apps/cli_options.h \
	apps/cli_output.c apps/cli_output.h \
	apps/cli_study.c apps/cli_study.h
dist_man_MANS = apps/ehl-spectral.1

# Benchmarks: not built by "make" or "make check"; "make bench" builds and
# runs them.  Pass arguments with BENCH_FLAGS="...".
EXTRA_PROGRAMS = apps/bench-conv apps/bench-solver apps/bench-thin
apps_bench_conv_SOURCES = apps/bench-conv.c
apps_bench_solver_SOURCES = apps/bench-solver.c
apps_bench_thin_SOURCES = apps/bench-thin.c
CLEANFILES += $(EXTRA_PROGRAMS)
BENCH_FLAGS =

bench: $(EXTRA_PROGRAMS)
	@for b in $(EXTRA_PROGRAMS); do \
	  echo "# ---- $$b $(BENCH_FLAGS)"; \
	  ./$$b $(BENCH_FLAGS) || exit 1; \
	done

# ---------------------------------------------------------------- tests

check_PROGRAMS = \
	tests/t-convolution \
	tests/t-reynolds \
	tests/t-solver \
	tests/t-limits \
	tests/t-thin \
	tests/t-study
tests_t_convolution_SOURCES = tests/t-convolution.c
tests_t_reynolds_SOURCES = tests/t-reynolds.c
tests_t_study_SOURCES = tests/t-study.c
tests_t_solver_SOURCES = tests/t-solver.c
tests_t_limits_SOURCES = tests/t-limits.c
tests_t_thin_SOURCES = tests/t-thin.c

dist_check_SCRIPTS = \
	tests/cli-bad-input.sh \
	tests/cli-output.sh \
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

clean-local: clean-local-tests
clean-local-tests:
	-rm -rf tests/pkgconfig.tmp
	-rm -f tests/*.vg.log

# ---------------------------------------------------------------- valgrind

VALGRIND_FLAGS = --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite \
	--track-origins=yes --quiet

check-valgrind: $(check_PROGRAMS)
if HAVE_VALGRIND
	@fail=0; \
	OPENBLAS_NUM_THREADS=1; export OPENBLAS_NUM_THREADS; \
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

.PHONY: bench check-valgrind clean-local-tests
