# Thin wrapper: `make verify` (the main job) and `make test` (the tests), from a fresh Debian 12 clone.
# BUILD_PACKAGES build demcheck and its tests; RUN_PACKAGES are the reference codes and the report's
# pictures, which `make verify` and `make test` run (so they install both lists).
BUILD_PACKAGES := cmake g++ make pkg-config libeigen3-dev libtomlplusplus-dev nlohmann-json3-dev \
                  libcli11-dev libfmt-dev libgtest-dev libbullet-dev libsqlite3-dev
RUN_PACKAGES   := lammps yade python3-matplotlib python3-numpy
BUILD    := build
JOBS     := $(shell nproc 2>/dev/null || echo 2)
VERIFY_ARGS ?=

.PHONY: all deps run-deps build verify test clean

all: build

deps:
	@./tools/install-deps.sh $(BUILD_PACKAGES)

# After deps, so that two package installs never run at once under make -j; before the build, so
# that a missing package stops `make verify` and `make test` before anything is compiled.
run-deps: deps
	@./tools/install-deps.sh $(RUN_PACKAGES)

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

verify: run-deps build
	./$(BUILD)/demcheck verify --out reports/verify $(VERIFY_ARGS)

# Every unit and integration test; never the mutation check (ctest -L mutation).
test: run-deps build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE mutation

clean:
	rm -rf $(BUILD)
