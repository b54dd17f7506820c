# CoArt Studio — top-level Makefile (in the manner of neovim's): thin wrappers around CMake + CTest.
#   make deps    install the Debian packages the project needs (idempotent, quick when all are present)
#   make         build Release into build/
#   make test    deps + build + ctest
#   make demo    deps + build + the main job (coart demo)
#   make bench   build + coart-bench, writing build/bench.json
#   make sanitize  the whole suite with AddressSanitizer + UBSan in build-sanitize/ (README "Hardening")
#   make fuzz    libFuzzer targets for every reader of untrusted input, FUZZ_SECONDS each, in build-fuzz/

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
  libavformat-dev libavcodec-dev libswresample-dev libavutil-dev \
  libpocketsphinx-dev libsphinxbase-dev pocketsphinx-en-us libespeak-ng-dev espeak-ng ffmpeg \
  libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev \
  xvfb xauth
# What `make fuzz` adds: clang 14 and its runtime libraries (libFuzzer, the sanitizers' clang runtime).
# `make sanitize` needs nothing more: GCC's libasan and libubsan come with g++.
FUZZ_PACKAGES := clang-14 libclang-rt-14-dev

SANITIZE_DIR ?= build-sanitize
FUZZ_DIR     ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?=
# Sanitizer builds: optimised enough that the suite runs in reasonable time, with the debug info that makes
# reports point at lines (line tables only for the big suite: they compile and link faster); NDEBUG as in
# Release, so what is checked is what ships.
SANITIZE_FLAGS := -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCOART_BUILD_BENCH=OFF
FUZZ_FLAGS := -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DCOART_BUILD_BENCH=OFF -DCOART_BUILD_TESTS=OFF -DCMAKE_CXX_COMPILER=clang++-14

.PHONY: all build deps fuzz-deps test demo bench sanitize fuzz clean

# $(call install-missing,PACKAGES): apt-get install those of PACKAGES that are not installed.
define install-missing
	@missing=""; \
	for p in $(1); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "make: installing$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $$missing; \
	else \
	  echo "make: all $(words $(1)) Debian packages present"; \
	fi
endef

all: build

deps:
	$(call install-missing,$(DEB_PACKAGES))

fuzz-deps:
	$(call install-missing,$(FUZZ_PACKAGES))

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

# Every test under ASan + UBSan (GCC's). A report ends its process with exit code 86 and is written to
# $(SANITIZE_DIR)/sanitizer-logs (children's stderr is often captured by the tests), printed here; any report
# fails the target even when the test that caught it passed. The folder is world-writable because a test runs
# children as an unprivileged user.
sanitize: deps
	@cmake -S . -B $(SANITIZE_DIR) -G Ninja $(SANITIZE_FLAGS) -DCOART_SANITIZE=ON -DCOART_WERROR=OFF \
	  > $(SANITIZE_DIR).configure.log 2>&1 || { cat $(SANITIZE_DIR).configure.log; exit 1; }
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	@rm -rf $(SANITIZE_DIR)/sanitizer-logs; mkdir -p -m 1777 $(SANITIZE_DIR)/sanitizer-logs
	@cd $(SANITIZE_DIR) && { ctest --output-on-failure -j $(JOBS); echo $$? > ctest.rc; } 2>&1 | tee ctest.log; \
	  rc=$$(cat ctest.rc); \
	  reports=$$(ls sanitizer-logs); \
	  for f in $$reports; do echo "=== $(SANITIZE_DIR)/sanitizer-logs/$$f"; cat sanitizer-logs/$$f; done; \
	  ub=$$(grep -c 'runtime error:' ctest.log); \
	  if [ -n "$$reports" ] || [ "$$ub" -gt 0 ]; then \
	    echo "make sanitize: $$(echo $$reports | wc -w) sanitizer logs, $$ub UBSan reports in $(SANITIZE_DIR)/ctest.log"; exit 1; fi; \
	  exit $$rc

# libFuzzer (clang) targets, only the libraries they need; seeds made by the normal build's coart.
fuzz: deps fuzz-deps
	@$(MAKE) --no-print-directory build
	@cmake -S . -B $(FUZZ_DIR) -G Ninja $(FUZZ_FLAGS) -DCOART_FUZZ=ON -DCOART_WERROR=OFF \
	  > $(FUZZ_DIR).configure.log 2>&1 \
	  || { cat $(FUZZ_DIR).configure.log; exit 1; }
	cmake --build $(FUZZ_DIR) -j $(JOBS) --target coart_fuzzers
	@rm -rf $(FUZZ_DIR)/fuzz-seeds
	fuzz/make-seeds.sh $(BUILD_DIR)/bin/coart $(FUZZ_DIR)/fuzz/coart-fuzz-layered-seeds $(FUZZ_DIR)/fuzz-seeds
	fuzz/run-fuzzers.sh $(FUZZ_DIR) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log $(SANITIZE_DIR) $(SANITIZE_DIR).configure.log \
	  $(FUZZ_DIR) $(FUZZ_DIR).configure.log
