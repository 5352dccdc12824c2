# mk/build.mk - the build proper (called by the top-level Makefile once packages are present).
# SAN=1 builds everything under build/asan with the sanitizers; FUZZ=1 builds the libraries and
# the libFuzzer targets under build/fuzz with clang (make fuzz); otherwise build/rel and bin/.

CC ?= cc
WERROR ?=
WARN = -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wno-unused-parameter $(WERROR)
STD = -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE
# OpenMP SIMD directives only (no threads) for the element loops of the 6-DOF engine; no errno from
# the math functions and no trapping floating-point exceptions (nothing reads either), so that sqrt
# and the selects of those loops vectorise.
SIMD = -fopenmp-simd -fno-math-errno -fno-trapping-math

SANITIZE = -fsanitize=address,undefined -fno-sanitize-recover=undefined
ifeq ($(FUZZ),1)
# libFuzzer is clang's: Debian's clang-14 with libclang-rt-14-dev (deploy/deps.sh fuzz).
CC := $(shell command -v clang-14 || echo clang)
O := build/fuzz
BIN := build/fuzz/bin
OPT := -O1 -g -fno-omit-frame-pointer $(SANITIZE) -fsanitize=fuzzer-no-link
# clang's own warnings that gcc (the -Werror build) does not give: designated initialisers that
# leave fields zero, and OpenMP SIMD loops it does not vectorise at -O1
WARN += -Wno-missing-field-initializers -Wno-pass-failed
else ifeq ($(SAN),1)
O := build/asan
BIN := build/asan/bin
OPT := -O1 -g -fno-omit-frame-pointer $(SANITIZE)
else
O := build/rel
BIN := bin
OPT := -O2 -g
endif

SOLVER_PKGS = gsl jansson
SERVER_PKGS = libmicrohttpd sqlite3 libpq nettle
PLOT_PKGS = plplot
pc_cflags = $(shell pkg-config --cflags $(1))
pc_libs = $(shell pkg-config --libs $(1))

GIT_COMMIT := $(shell git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
GIT_DIRTY := $(shell test -z "$$(git status --porcelain --untracked-files=no 2>/dev/null)" || echo -dirty)
BUILD_FLAGS := $(OPT)
# Layers: the solver's stage folders see one another and the public API; the CLI and the server
# see only the public API (include/wt) and their own folder, so including a solver header from
# them fails to compile.
SOLVER_DIRS := core input projectile target trajectory tract waves study output
PUBLIC_INC := -Iinclude
SOLVER_INC := $(PUBLIC_INC) -Isolver $(addprefix -Isolver/,$(SOLVER_DIRS))
SERVER_INC := -Iserver $(PUBLIC_INC)
CLI_INC := -Icli $(PUBLIC_INC)
CPPFLAGS += -I$(O)/gen
CFLAGS_ALL = $(STD) $(WARN) $(OPT) $(SIMD) $(CPPFLAGS) $(call pc_cflags,$(SOLVER_PKGS))
CFLAGS_SOLVER = $(CFLAGS_ALL) $(SOLVER_INC)
LDFLAGS_ALL = $(OPT)

SOLVER_SRC := $(wildcard solver/*.c $(addsuffix /*.c,$(addprefix solver/,$(SOLVER_DIRS))))
SERVER_SRC := $(filter-out server/main.c,$(wildcard server/*.c))
SOLVER_OBJ := $(SOLVER_SRC:%.c=$(O)/%.o)
CLI_OBJ := $(patsubst cli/%.c,$(O)/cli/%.o,$(wildcard cli/*.c))
# wtd carries its schema, migrations and OpenAPI text compiled in (mk/embed.sh).
# and the viewer (server/www/, with the example cases its editor starts from; the pages' shared
# pieces, server/www/*.inc, are put into the pages by mk/embed.sh).
EMBED_SRC := schema/store.sql $(sort $(wildcard schema/migrations/*.sql)) $(sort $(wildcard schema/postgresql/*.sql)) \
             $(wildcard schema/openapi.yaml) $(sort $(filter-out %.inc,$(wildcard server/www/*))) \
             $(sort $(wildcard clients/examples/*.json))
SERVER_OBJ := $(SERVER_SRC:%.c=$(O)/%.o) $(if $(SERVER_SRC),$(O)/gen/embed.o)
UNIT_SRC := $(wildcard tests/unit/test_*.c)
UNIT_BIN := $(UNIT_SRC:tests/unit/%.c=$(O)/tests/%)
VAL_SRC := $(wildcard tests/validation/val_*.c)
VAL_BIN := $(VAL_SRC:tests/validation/%.c=$(O)/val/%)
BENCH_SRC := $(wildcard bench/bench_*.c)
BENCH_BIN := $(BENCH_SRC:bench/%.c=$(O)/bench/%)
TEST_HELPER_SRC := $(wildcard tests/lib/*.c)
TEST_HELPER_OBJ := $(TEST_HELPER_SRC:%.c=$(O)/%.o)
LIBCHECK := $(O)/libwtcheck.a
# Independent reference solvers shared by validation programs and benchmarks.
VAL_HELPER_SRC := $(wildcard tests/validation/lib/*.c)
VAL_HELPER_OBJ := $(VAL_HELPER_SRC:%.c=$(O)/%.o)
.SECONDARY: $(VAL_HELPER_OBJ)

LIBWT := $(O)/libwt.a
LIBWTD := $(O)/libwtd.a
SOLVER_LIBS = $(call pc_libs,$(SOLVER_PKGS)) -lm
SERVER_LIBS = $(call pc_libs,$(SERVER_PKGS)) -lpthread
PLOT_LIBS = $(call pc_libs,$(PLOT_PKGS))

HAVE_SERVER := $(wildcard server/main.c)
# The fuzz targets (tests/fuzz/fuzz_NAME.c): replayed on their corpus by every build, fuzzed by
# libFuzzer under FUZZ=1. The routes target needs the server.
FUZZ_TARGETS := case stl voxels calibration $(if $(HAVE_SERVER),routes)
FUZZ_REPLAY := $(FUZZ_TARGETS:%=$(O)/tests/fuzz_%)
TARGETS := $(BIN)/wt $(if $(HAVE_SERVER),$(BIN)/wtd) $(FUZZ_REPLAY) $(UNIT_BIN)

.PHONY: all check layers test validate bench run demo lint fuzz FORCE
all: layers $(TARGETS)

# The include lines against the layers (mk/layers.sh): the CLI and the server see only
# include/wt, a stage only the stages before it, the physics stages no Jansson.
layers:
	@sh mk/layers.sh

# Commit and flags of this build, rewritten only when they change (run.c includes it).
BUILD_INFO := $(O)/gen/build_info.h
$(BUILD_INFO): FORCE
	@mkdir -p $(dir $@)
	@printf '#define WT_GIT_COMMIT "%s"\n#define WT_BUILD_FLAGS "%s"\n' '$(GIT_COMMIT)$(GIT_DIRTY)' '$(BUILD_FLAGS)' > $@.tmp
	@cmp -s $@.tmp $@ && rm -f $@.tmp || mv $@.tmp $@
$(O)/solver/run.o: $(BUILD_INFO)

-include $(SOLVER_OBJ:.o=.d) $(CLI_OBJ:.o=.d) $(SERVER_OBJ:.o=.d) $(TEST_HELPER_OBJ:.o=.d) $(VAL_HELPER_OBJ:.o=.d)

$(O)/tests/lib/%.o: tests/lib/%.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_SOLVER) $(call pc_cflags,$(PLOT_PKGS)) -MMD -MP -c $< -o $@
$(LIBCHECK): $(TEST_HELPER_OBJ)
	rm -f $@ && ar rcs $@ $^
$(O)/server/%.o: server/%.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) $(SERVER_INC) $(call pc_cflags,$(SERVER_PKGS)) -MMD -MP -c $< -o $@
$(O)/gen/embed.c: mk/embed.sh $(EMBED_SRC) $(wildcard server/www/*.inc)
	@mkdir -p $(dir $@)
	sh mk/embed.sh $(EMBED_SRC) > $@.tmp && mv $@.tmp $@
$(O)/gen/embed.o: $(O)/gen/embed.c
	$(CC) $(CFLAGS_ALL) -Iserver -c $< -o $@
$(O)/cli/%.o: cli/%.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) $(CLI_INC) -MMD -MP -c $< -o $@
$(O)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_SOLVER) -MMD -MP -c $< -o $@

# The 6-DOF element loops may fuse multiply-adds (the AVX2 and AVX-512 clones have FMA).
$(O)/solver/trajectory/traj6d.o: CFLAGS_SOLVER += -ffp-contract=fast

# Each library's exported names are checked against its API (mk/symbols.sh).
$(LIBWT): $(SOLVER_OBJ) mk/symbols.sh
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $(SOLVER_OBJ)
	@sh mk/symbols.sh wt $@ || { rm -f $@; exit 1; }
$(LIBWTD): $(SERVER_OBJ) mk/symbols.sh
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $(SERVER_OBJ)
	@sh mk/symbols.sh wtd $@ || { rm -f $@; exit 1; }
LIBWTD_IF := $(if $(SERVER_OBJ),$(LIBWTD))

$(BIN)/wt: $(CLI_OBJ) $(LIBWT)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS_ALL) -o $@ $^ $(SOLVER_LIBS) -lpthread
$(BIN)/wtd: $(O)/server/main.o $(LIBWTD) $(LIBWT)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS_ALL) -o $@ $^ $(SERVER_LIBS) $(SOLVER_LIBS)

# Solver unit tests link libwt alone; the server's (test_server_*) link libwtd as well.
$(O)/tests/test_server_%: tests/unit/test_server_%.c $(LIBCHECK) $(LIBWTD_IF) $(LIBWT)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) $(SERVER_INC) $(call pc_cflags,$(SERVER_PKGS)) -Itests/lib -o $@ $^ $(SERVER_LIBS) $(SOLVER_LIBS)
$(O)/tests/test_%: tests/unit/test_%.c $(LIBCHECK) $(LIBWT)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_SOLVER) -Itests/lib -o $@ $^ $(SOLVER_LIBS) -lpthread
# A fuzz target with the corpus replay of tests/fuzz/replay.c (any compiler), or with libFuzzer's
# main (FUZZ=1, clang). The routes target reaches the server's headers, as its unit tests do.
FUZZ_CFLAGS = $(CFLAGS_ALL) $(PUBLIC_INC) -Itests/fuzz
$(O)/tests/fuzz_routes: tests/fuzz/fuzz_routes.c tests/fuzz/replay.c $(LIBWTD_IF) $(LIBWT)
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) $(SERVER_INC) $(call pc_cflags,$(SERVER_PKGS)) -o $@ $^ $(SERVER_LIBS) $(SOLVER_LIBS)
$(O)/tests/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/replay.c $(LIBWT)
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) -o $@ $^ $(SOLVER_LIBS) -lpthread
$(O)/fuzz/fuzz_routes: tests/fuzz/fuzz_routes.c $(LIBWTD_IF) $(LIBWT)
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) $(SERVER_INC) $(call pc_cflags,$(SERVER_PKGS)) -fsanitize=fuzzer -o $@ $^ $(SERVER_LIBS) $(SOLVER_LIBS)
$(O)/fuzz/fuzz_%: tests/fuzz/fuzz_%.c $(LIBWT)
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) -fsanitize=fuzzer -o $@ $^ $(SOLVER_LIBS) -lpthread
$(O)/val/val_%: tests/validation/val_%.c $(VAL_HELPER_OBJ) $(LIBCHECK) $(LIBWT)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_SOLVER) $(call pc_cflags,$(PLOT_PKGS)) -Itests/lib -Itests/validation/lib -o $@ $^ $(PLOT_LIBS) $(SOLVER_LIBS)
$(O)/bench/bench_%: bench/bench_%.c $(VAL_HELPER_OBJ) $(LIBCHECK) $(LIBWT)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_SOLVER) -Itests/lib -Itests/validation/lib -o $@ $^ $(PLOT_LIBS) $(SOLVER_LIBS)

# The browser tests' npm packages, exactly as the lock file pins them (playwright-core only:
# it launches Debian's /usr/bin/chromium and downloads no browser).
BROWSER_MODULES := tests/browser/node_modules/.package-lock.json
$(BROWSER_MODULES): tests/browser/package.json tests/browser/package-lock.json
	cd tests/browser && npm ci --no-audit --no-fund --ignore-scripts
	@touch $@

test: all $(VAL_BIN) $(BROWSER_MODULES)
	@WT_BUILD=$(O) WT_BIN=$(BIN) sh tests/run.sh

check: all
	@WT_BUILD=$(O) WT_BIN=$(BIN) sh tests/run.sh unit

validate: $(VAL_BIN)
	@WT_BUILD=$(O) sh tests/validation/run.sh

bench: $(BENCH_BIN)
	@WT_BUILD=$(O) WT_BIN=$(BIN) sh bench/run.sh

run: all
	@mkdir -p var
	$(BIN)/wtd --listen 127.0.0.1:8080 --db var/wt.db

demo: all
	@WT_BIN=$(BIN) sh clients/demo.sh

lint:
	cppcheck --quiet --error-exitcode=1 --enable=warning,performance,portability --inline-suppr \
	  --suppress=missingIncludeSystem $(SOLVER_INC) -Iserver solver cli server tests/unit

# Each libFuzzer target for FUZZ_SECONDS (tests/fuzz/run.sh): new inputs go to build/fuzz/corpus,
# crashes to build/fuzz/artifacts. FUZZ_TARGETS="case stl" picks some.
FUZZ_SECONDS ?= 60
fuzz: $(FUZZ_TARGETS:%=$(O)/fuzz/fuzz_%)
	@FUZZ_BUILD=$(O) sh tests/fuzz/run.sh $(FUZZ_SECONDS) $(FUZZ_TARGETS)
