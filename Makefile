# The two commands a newcomer needs (README): make demo, make test.
# Both run the idempotent setup step first, then configure and build with CMake (Release, build/).
JOBS ?= $(shell nproc)
BUILD ?= build
CMAKE_FLAGS ?=

.PHONY: demo test setup build clean format

setup:
	@bash scripts/setup.sh

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@bash examples/demo/run.sh $(BUILD)/bin out/demo

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

format:
	find lib tools tests bench -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD) out
