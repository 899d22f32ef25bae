# Thin wrapper over scripts/ and the CMake presets.
.PHONY: deps build run test bench debug clean

deps:
	bash scripts/install-deps

build:
	cmake --preset release >/dev/null
	cmake --build --preset release

run: build
	bash scripts/default-experiment

test: build
	ctest --preset release

bench: build
	bash scripts/run-bench

debug:
	cmake --preset debug >/dev/null
	cmake --build --preset debug
	ctest --preset debug

clean:
	rm -rf build
