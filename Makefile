# corticomap: the two commands a new machine needs are `make demo` and `make test`.
BUILD  ?= build
JOBS   ?= $(shell nproc)
PYTHON := .venv/bin/python
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
# ccache, where installed, makes rebuilds in other checkouts cheap; nothing depends on it.
CCACHE := $(shell command -v ccache 2>/dev/null)
ifneq ($(CCACHE),)
CMAKE_FLAGS += -DCMAKE_CXX_COMPILER_LAUNCHER=$(CCACHE) -DCMAKE_C_COMPILER_LAUNCHER=$(CCACHE)
endif
# CI builds treat warnings as errors (the main build; the sanitizer and fuzzing builds, at other
# optimisation levels and with clang, keep warnings as warnings).
ifeq ($(CI),true)
WERROR_FLAGS := -DCM_WERROR=ON
endif
# What `make lint` / `make format` check and rewrite (clang-format), and what clang-tidy reads.
FORMAT_FILES = $(shell git ls-files 'lib/*.h' 'lib/*.cpp' 'apps/*.h' 'apps/*.cpp' 'bindings/*.h' 'bindings/*.cpp' \
                 'test/*.h' 'test/*.cpp' 'kernels/*.h')

.PHONY: build deps venv configure test test-cpp test-python demo bench clean test-sanitize fuzz fuzz-ci fuzz-build \
        lint lint-format lint-tidy lint-python format test-install test-consumer

build: deps venv configure
	cmake --build $(BUILD) -j$(JOBS)
	$(PYTHON) scripts/setup-anatomy.py

deps:
	@bash scripts/install-deps.sh

venv: deps
	@bash scripts/setup-venv.sh

configure: venv
	@if [ ! -f $(BUILD)/CMakeCache.txt ]; then \
	  cmake -S . -B $(BUILD) $(CMAKE_FLAGS) $(WERROR_FLAGS) -DPython_EXECUTABLE=$(CURDIR)/$(PYTHON); fi

test: build
	$(MAKE) --no-print-directory test-cpp test-python

test-cpp:
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

test-python:
	CORTICOMAP_DATA_DIR=$(CURDIR) CORTICOMAP_CLI=$(CURDIR)/$(BUILD)/bin/corticomap CORTICOMAP_VIEW=$(CURDIR)/$(BUILD)/bin/corticomap-view \
	  $(PYTHON) -m pytest -q test/python

demo: build
	bash scripts/demo.sh $(BUILD)

# The whole benchmark (field, map, plan), 11 interleaved repeats with the baselines: medians and spreads,
# machine and load; writes out/bench/bench.json and the generated section of docs/benchmarks.md, which
# also says which medians lie outside the previous run's min-max (the previous bench.json, kept as
# out/bench/bench-previous.json).
bench: build
	@mkdir -p out/bench
	@if [ -f out/bench/bench.json ]; then cp out/bench/bench.json out/bench/bench-previous.json; \
	  else rm -f out/bench/bench-previous.json; fi
	$(PYTHON) -m corticomap.bench all --repeats 11 --out out/bench/bench.json --doc docs/benchmarks.md \
	  $$([ -f out/bench/bench-previous.json ] && echo --previous out/bench/bench-previous.json)

# Static checks: formatting (clang-format), clang-tidy over lib/ (.clang-tidy; needs the build's
# compile_commands.json; files unchanged since their last clean check are skipped), ruff over the
# Python (pyproject.toml). `make format` applies clang-format.
lint: lint-format lint-tidy lint-python

lint-format:
	clang-format --dry-run -Werror $(FORMAT_FILES)

lint-tidy: configure
	nice python3 scripts/lint-tidy.py $(BUILD) -j$(JOBS)

lint-python: venv
	$(PYTHON) -m ruff check .

format:
	clang-format -i $(FORMAT_FILES)

# `pip install .` into a fresh venv, then the Python tests against the installed package and CLI.
test-install: deps
	bash scripts/test-install.sh

# `cmake --install` into a temporary prefix, then an out-of-tree find_package(corticomap) program.
test-consumer: build
	bash scripts/test-consumer.sh $(BUILD)

# ---- Reliability (docs/reliability.md): sanitizers and fuzzing, each in its own build folder ----
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
# -O1 with line tables (-g1: stack traces name file:line at a fraction of -g's compile time) and
# assertions on (Eigen's index checks included): findings abort with a stack trace.
CHECKED_FLAGS := -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1"
# UBSan errors abort (the build also has -fno-sanitize-recover); leaks of uninstrumented third-party
# libraries (PoCL, the LLVM it embeds) are suppressed by test/lsan.supp, ours are errors.
# intercept_tls_get_addr=0: GCC 12's runtime (and LLVM's up to 16) takes a dynamic TLS block whose
# start is 16 bytes past a 4 KiB boundary for a glibc-2.19 block with a size header, reads garbage
# as its range, and LeakSanitizer's tracer dies scanning it at exit ("Tracer caught signal 11",
# google/sanitizers#1322): test_mapping's OpenClResamplingAgreesWithCpu did so 19 of 30 runs, 0 of
# 30 with the flag. Dynamic TLS (PoCL's) is then not scanned for roots; static TLS still is.
SANITIZER_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:intercept_tls_get_addr=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/test/lsan.supp:print_suppressions=0
BADINPUT_TEST := test/python/test_badinput.py

# ASan + UBSan build of the CLI and the C++ tests; runs the C++ tests and the CLI bad-input test
# (the Python package itself comes from the regular build, only the CLI is sanitized).
test-sanitize: build
	@if [ ! -f $(ASAN_BUILD)/CMakeCache.txt ]; then \
	  cmake -S . -B $(ASAN_BUILD) $(CMAKE_FLAGS) $(CHECKED_FLAGS) -DCM_SANITIZE=ON \
	    -DPython_EXECUTABLE=$(CURDIR)/$(PYTHON); fi
	cmake --build $(ASAN_BUILD) -j$(JOBS) --target corticomap cpp-tests
	cd $(ASAN_BUILD) && $(SANITIZER_ENV) ctest --output-on-failure -j$(JOBS)
	@if [ -f $(BADINPUT_TEST) ]; then \
	  echo "$(SANITIZER_ENV) CORTICOMAP_CLI=$(CURDIR)/$(ASAN_BUILD)/bin/corticomap $(PYTHON) -m pytest -q $(BADINPUT_TEST)"; \
	  $(SANITIZER_ENV) CORTICOMAP_CLI=$(CURDIR)/$(ASAN_BUILD)/bin/corticomap $(PYTHON) -m pytest -q $(BADINPUT_TEST); \
	else echo "test-sanitize: $(BADINPUT_TEST) does not exist yet, CLI bad-input run skipped"; fi

# libFuzzer harnesses (test/fuzz), clang, only the modules they link.
fuzz-build: deps
	@if [ ! -f $(FUZZ_BUILD)/CMakeCache.txt ]; then \
	  cmake -S . -B $(FUZZ_BUILD) $(CMAKE_FLAGS) $(CHECKED_FLAGS) -DCM_FUZZ=ON \
	    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang; fi
	cmake --build $(FUZZ_BUILD) -j$(JOBS) --target fuzzers

# Each harness for FUZZ_SECONDS (make fuzz FUZZ_SECONDS=600 FUZZERS="ply stl" for a longer run).
fuzz: fuzz-build
	bash scripts/run-fuzzers.sh $(FUZZ_BUILD) $(FUZZ_SECONDS) $(FUZZERS)

fuzz-ci: fuzz-build
	bash scripts/run-fuzzers.sh $(FUZZ_BUILD) 15

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD)
