# Set-up and the main jobs. Each target installs what is missing first (scripts/install-deps).
BUILD ?= build
JOBS ?= $(shell nproc)
EXAMPLE ?= shaders/reference
# The sanitizer build `make test` adds (docs/FUZZING.md): ASan + UBSan over the unit tests that need
# no GL (llvmpipe under ASan is slow and Mesa leaks), selected by their ctest labels.
ASAN_BUILD ?= build-asan
ASAN_TARGETS ?= unit_common unit_spec unit_lint unit_model unit_hostlint
ASAN_LABELS ?= ^(common|spec|lint|model|hostlint)$$
ASAN_EXCLUDE ?= ^(e2e|gl|cli)$$

.PHONY: all deps configure build demo test test-asan bench clean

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
	$(MAKE) test-asan

# Skipped (with a message) when the compiler cannot link -fsanitize=address,undefined.
test-asan: deps
	@if echo 'int main() { return 0; }' | $${CXX:-c++} -x c++ -fsanitize=address,undefined \
	     -o /dev/null - 2>/dev/null; then \
	  cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS=-O1 -DFIATLUX_SANITIZE=ON \
	    >/dev/null && \
	  cmake --build $(ASAN_BUILD) -j$(JOBS) --target $(ASAN_TARGETS) && \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j$(JOBS) -L '$(ASAN_LABELS)' \
	    -LE '$(ASAN_EXCLUDE)'; \
	else echo "test-asan: $${CXX:-c++} cannot link -fsanitize=address,undefined: skipped"; fi

bench: build
	bench/run

clean:
	rm -rf $(BUILD) $(ASAN_BUILD)
