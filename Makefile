# Set-up and the main jobs. Each target installs what is missing first (scripts/install-deps).
BUILD ?= build
JOBS ?= $(shell nproc)
EXAMPLE ?= shaders/reference

.PHONY: all deps configure build demo test bench clean

all: build

deps:
	scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo

build: configure
	cmake --build $(BUILD) -j$(JOBS)

# The main job on the bundled example submission.
# The reference solution passes; the bundled student submission fails one term and is diagnosed;
# the slides' own example stops at lint.
demo: build
	$(BUILD)/fiatlux check $(EXAMPLE)/shader.vert $(EXAMPLE)/shader.frag
	-$(BUILD)/fiatlux check shaders/examples/student/shader.vert shaders/examples/student/shader.frag
	-$(BUILD)/fiatlux lint shaders/examples/seed-slides/shader.vert shaders/examples/seed-slides/shader.frag

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

bench: build
	bench/run

clean:
	rm -rf $(BUILD)
