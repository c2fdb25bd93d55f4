# Convenience front end over CMake; README.md's two commands are `make demo` and `make test`.
BUILD ?= build
JOBS ?= $(shell nproc)
REEL_WERROR ?= OFF

.PHONY: all configure build test demo clean

all: build

configure:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DREEL_WERROR=$(REEL_WERROR)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# PoCL runs the kernels on this machine's cores; ctest -j 2 keeps two suites busy.
test: build
	cd $(BUILD) && ctest --output-on-failure -j 2

# Renders the default job (48 frames of builtin:demo at 640x360) into out/demo/: EXRs, PNG
# previews and stats.csv. --overwrite replaces the frames of an earlier `make demo`, so running
# it twice works (without it, reel refuses to overwrite existing frames).
demo: build
	$(BUILD)/renderer/reel render configs/demo.yaml --overwrite

clean:
	rm -rf $(BUILD)
