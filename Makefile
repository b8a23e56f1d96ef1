# Thin wrapper: `make verify` (the main job) and `make test` (the tests), from a fresh Debian 12 clone.
# The build (cmake, compilers, libraries) and the reference codes the tests and `make verify` run.
PACKAGES := cmake g++ make pkg-config libeigen3-dev libtomlplusplus-dev nlohmann-json3-dev \
            libcli11-dev libfmt-dev libgtest-dev libbullet-dev libsqlite3-dev lammps yade \
            python3-matplotlib python3-numpy
BUILD    := build
JOBS     := $(shell nproc 2>/dev/null || echo 2)
VERIFY_ARGS ?=

.PHONY: all deps build verify test clean

all: build

deps:
	@./tools/install-deps.sh $(PACKAGES)

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

verify: build
	./$(BUILD)/demcheck verify --out reports/verify $(VERIFY_ARGS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD)
