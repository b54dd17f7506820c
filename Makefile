# CoArt Studio — top-level Makefile (in the manner of neovim's): thin wrappers around CMake + CTest.
#   make deps    install the Debian packages the project needs (idempotent, quick when all are present)
#   make         build Release into build/
#   make test    deps + build + ctest
#   make demo    deps + build + the main job (coart demo)
#   make bench   build + coart-bench, writing build/bench.json

BUILD_DIR  ?= build
BUILD_TYPE ?= Release
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
DEMO_OUT   ?= demo-out
WERROR     := $(if $(filter true 1 yes,$(CI)),ON,OFF)
SUDO       := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

# Exactly what the build, the tests and the demo use (Debian 12 names).
DEB_PACKAGES := \
  cmake ninja-build g++ pkg-config ccache \
  qt6-base-dev qt6-svg-dev qt6-charts-dev libqt6opengl6-dev \
  gstreamer1.0-plugins-base gstreamer1.0-plugins-good \
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev libopencv-photo-dev \
  libopencv-video-dev \
  libeigen3-dev libdlib-dev libdlib-data libblas-dev liblapack-dev libjpeg-dev libpng-dev \
  libsqlite3-dev zlib1g-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev libzip-dev \
  liblo-dev libexpat1-dev libmagick++-6.q16-dev \
  xvfb xauth

.PHONY: all build deps test demo bench clean

all: build

deps:
	@missing=""; \
	for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $$missing; \
	else \
	  echo "make deps: all $(words $(DEB_PACKAGES)) Debian packages present"; \
	fi

build:
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DCOART_WERROR=$(WERROR) > $(BUILD_DIR).configure.log 2>&1 \
	  || { cat $(BUILD_DIR).configure.log; exit 1; }
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: deps
	@$(MAKE) --no-print-directory build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

demo: deps
	@$(MAKE) --no-print-directory build
	$(BUILD_DIR)/bin/coart demo --out $(DEMO_OUT)
	@if [ -z "$(NO_GUI)" ] && [ -n "$$DISPLAY" ]; then \
	  echo "opening the studio on $(DEMO_OUT)/demo.coart (NO_GUI=1 skips this)"; \
	  $(BUILD_DIR)/bin/coart-studio $(DEMO_OUT)/demo.coart & \
	fi

bench: build
	$(BUILD_DIR)/bin/coart-bench --benchmark_out=$(BUILD_DIR)/bench.json --benchmark_out_format=json

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log
