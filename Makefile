# woundtract - top-level targets. Each one first makes sure the Debian packages are present
# (deploy/deps.sh installs the missing ones when run as root), then builds with mk/build.mk,
# which may query pkg-config because the packages exist by then.
#
#   make            bin/wt, bin/wtd and the solver library
#   make check      the unit tests alone (under 30 s)
#   make test       the whole suite (unit, validation checks, service, browser, fuzz corpus)
#   make asan       the whole suite under AddressSanitizer + UndefinedBehaviorSanitizer
#   make validate   the seed comparisons -> docs/validation.md (+ SVG plots)
#   make bench      benchmarks -> bench/RESULTS.md
#   make run        wtd in the foreground on ./var/wt.db; the viewer at http://127.0.0.1:8080/
#   make demo       wtd on a free loopback port, one example case end to end, then stop
#   make lint       cppcheck
#   make fuzz       each libFuzzer target for FUZZ_SECONDS (60) under ASan/UBSan (clang-14)
#   make clean

SUB = $(MAKE) --no-print-directory -f mk/build.mk
DEPS = sh deploy/deps.sh ensure

.PHONY: all check test asan validate bench run demo lint fuzz clean deps
all:      ; @$(DEPS) && $(SUB) all
check:    ; @$(DEPS) && $(SUB) all && $(SUB) check
test:     ; @$(DEPS) build test browser && $(SUB) all && $(SUB) test
asan:     ; @$(DEPS) && $(SUB) SAN=1 all && $(SUB) SAN=1 test
validate: ; @$(DEPS) && $(SUB) all && $(SUB) validate
bench:    ; @$(DEPS) bench && $(SUB) all && $(SUB) bench
run:      ; @$(DEPS) && $(SUB) all && $(SUB) run
demo:     ; @$(DEPS) && $(SUB) all && $(SUB) demo
lint:     ; @$(DEPS) lint && $(SUB) lint
fuzz:     ; @$(DEPS) build fuzz && $(SUB) FUZZ=1 fuzz
deps:     ; @$(DEPS) all
clean:    ; rm -rf build bin
