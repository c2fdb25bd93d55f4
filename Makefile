# Convenience front end over CMake; README.md's two commands are `make demo` and `make test`.
# `make test` is also what CI runs (.ci/run). `make unit` is the plain suite alone.
BUILD ?= build
JOBS ?= $(shell nproc)
REEL_WERROR ?= OFF

.PHONY: all configure build test unit assets sanitize fuzz demo clean oclgrind-dragon

all: build

configure:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DREEL_WERROR=$(REEL_WERROR)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The whole proof, in this order: the plain suite (every label), the suite under ASan+UBSan
# without its slow end-to-end labels, then each libFuzzer target for FUZZ_SECONDS (default
# 60). The last two share the instrumented build directory build-sanitize; .ci/sanitize has
# the measured time of each step.
test: unit
	REEL_WERROR=$(REEL_WERROR) bash .ci/sanitize
	REEL_WERROR=$(REEL_WERROR) bash .ci/fuzz

# PoCL runs the kernels on this machine's cores; ctest -j 2 keeps two suites busy. The one
# check of minutes, dragon_res3 built under Oclgrind, is left to `make oclgrind-dragon`.
unit: assets build
	cd $(BUILD) && ctest --output-on-failure --no-tests=error -j 2 -LE '^oclgrind-dragon$$'

# The tests read ../shared/data in place; without it configure leaves them out.
assets:
	@test -d ../shared/data || { echo "make: the tests read their assets from ../shared/data," \
		"which does not exist: clone reel beside shared/" >&2; exit 1; }

oclgrind-dragon: build
	cd $(BUILD) && ctest --output-on-failure -L '^oclgrind-dragon$$'


sanitize:
	REEL_WERROR=$(REEL_WERROR) bash .ci/sanitize

fuzz:
	REEL_WERROR=$(REEL_WERROR) bash .ci/fuzz

# Renders the default job (48 frames of builtin:demo at 640x360) into out/demo/: EXRs, PNG
# previews and stats.csv. --overwrite replaces the frames of an earlier `make demo`, so running
# it twice works (without it, reel refuses to overwrite existing frames).
demo: configure
	cmake --build $(BUILD) -j $(JOBS) --target reel
	$(BUILD)/renderer/reel render configs/demo.yaml --overwrite

clean:
	rm -rf $(BUILD) build-sanitize
