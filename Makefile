# Penumbra: `make run` (demo) and `make test` (the whole suite). Both install what is missing
# (tools/setup.sh), configure CMake (Release) in build/ and build first.
BUILD ?= build
JOBS ?= 2
CMAKE_ARGS ?=
LAVAPIPE := /usr/share/vulkan/icd.d/lvp_icd.x86_64.json

.PHONY: all setup configure build run test clean

all: build

setup:
	bash tools/setup.sh

configure: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS)

build: configure
	cmake --build $(BUILD) -j$(JOBS)

# In a window when a display exists; otherwise headless, writing out/demo.png.
run: build
	@mkdir -p out
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
	  ./$(BUILD)/penumbra; \
	else \
	  echo "no display: rendering headless to out/demo.png"; \
	  ./$(BUILD)/penumbra --headless --frames 60 --screenshot out/demo.png; \
	fi

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

clean:
	rm -rf $(BUILD) out
