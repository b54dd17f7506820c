# CoArt Studio — top-level Makefile (in the manner of neovim's): thin wrappers around CMake + CTest.
#   make deps    install the Debian packages the project needs (idempotent, quick when all are present)
#   make         deps + build Release into build/
#   make test    deps + build + ctest
#   make demo    demo-deps + the two programs only (not the tests) + the main job (coart demo); NO_GUI=1: coart only
#   make package demo-deps + the programs and their data (not the tests) + build/coart-studio_VERSION_ARCH.deb, lintian
#   make startup the programs' start-up times (hyperfine, medians of whole-process runs)
#   make bench   build + coart-bench, writing build/bench.json
#   make sanitize  the whole suite with AddressSanitizer + UBSan in build-sanitize/ (README "Hardening")
#   make soak    the live preview streaming two hours' worth of frames, memory per streamed minute (SOAK_FRAMES)
#   make tsan    the tests whose threads share a project or frames, under ThreadSanitizer, in build-tsan/
#   make fuzz    libFuzzer targets for every reader of untrusted input, FUZZ_SECONDS each, in build-fuzz/

BUILD_DIR  ?= build
BUILD_TYPE ?= Release
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
DEMO_OUT   ?= demo-out
WERROR     := $(if $(filter true 1 yes,$(CI)),ON,OFF)
SUDO       := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

# What the two programs need to build and to run the demo (Debian 12 names): all that `make demo` installs.
# pocketsphinx-en-us (the lip-sync's speech model), libdlib-data (the landmark model) and GStreamer's base plugins
# are read at run time.
PROGRAM_PACKAGES := \
  cmake ninja-build g++ pkg-config \
  qt6-base-dev qt6-svg-dev qt6-charts-dev libqt6opengl6-dev \
  gstreamer1.0-plugins-base \
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev libopencv-photo-dev \
  libopencv-video-dev \
  libeigen3-dev libdlib-dev libdlib-data libblas-dev liblapack-dev libjpeg-dev libpng-dev \
  libsqlite3-dev zlib1g-dev nlohmann-json3-dev libcli11-dev libzip-dev \
  liblo-dev libexpat1-dev \
  libavformat-dev libavcodec-dev libswresample-dev libswscale-dev libavutil-dev \
  libpocketsphinx-dev libsphinxbase-dev pocketsphinx-en-us \
  libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev
# What the programs read at run time beyond the demo: GStreamer's good plugins, for a camera or a stream as the
# live source (45 packages of their own on a fresh system, which the demo never opens).
LIVE_PACKAGES := gstreamer1.0-plugins-good
# help2man writes the man pages at build time; the rest is what test_install checks the install tree with (the
# desktop entry, the AppStream file, the MIME database through xdg-mime and gio, the bash completion).
INSTALL_TEST_PACKAGES := \
  help2man desktop-file-utils appstream shared-mime-info xdg-utils libglib2.0-bin bash-completion
# What the tests, coart-bench and the developer's rebuilds add: Google Benchmark; ImageMagick's PSD writer, eSpeak
# NG's voices and the ffmpeg program (test data); Xvfb; ccache. On a fresh machine these are a fifth of the
# packages (128 of 647) and of the time apt takes, and `make demo` uses none of them (docs/accuracy-and-benchmarks.md,
# "Fresh machine").
DEV_PACKAGES := \
  ccache libbenchmark-dev libmagick++-6.q16-dev libespeak-ng-dev espeak-ng ffmpeg xvfb xauth \
  $(INSTALL_TEST_PACKAGES)
# Exactly what the build, the tests, the demo and the live source use.
DEB_PACKAGES := $(PROGRAM_PACKAGES) $(LIVE_PACKAGES) $(DEV_PACKAGES)
# What `make package` adds to PROGRAM_PACKAGES: help2man for the man pages it ships, dpkg-shlibdeps (dpkg-dev) and
# `file` for CPack's dependencies, lintian to check the result; `make startup` needs hyperfine.
PACKAGE_PACKAGES := help2man dpkg-dev file lintian
STARTUP_PACKAGES := hyperfine
# What `make fuzz` adds: clang 14 and its runtime libraries (libFuzzer, the sanitizers' clang runtime).
# `make sanitize` needs nothing more: GCC's libasan and libubsan come with g++.
FUZZ_PACKAGES := clang-14 libclang-rt-14-dev

SANITIZE_DIR ?= build-sanitize
TSAN_DIR     ?= build-tsan
# The tests with threads that share one connection or frames: the db's, the live path's, the studio's.
TSAN_TESTS   ?= test_db test_live test_livepreview test_takes test_studio_locks test_studio_file test_pipeline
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

.PHONY: all configure build deps demo-deps fuzz-deps package-deps test demo package startup bench soak sanitize tsan fuzz clean

# dpkg's --force-unsafe-io: no fsync of every unpacked file before it is renamed into place. On a fresh system
# installing the demo's 462 packages is bound by those writes (docs/accuracy-and-benchmarks.md, "Fresh machine");
# what a crash in the middle risks is a package to reinstall, as with any interrupted apt run. DPKG_IO= turns it off.
DPKG_IO ?= --force-unsafe-io
APT_OPTIONS := --no-install-recommends $(if $(DPKG_IO),-o Dpkg::Options::=$(DPKG_IO))

# $(call install-missing,PACKAGES): apt-get install those of PACKAGES that are not installed.
define install-missing
	@missing=""; \
	for p in $(1); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "make: installing$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y $(APT_OPTIONS) $$missing; \
	else \
	  echo "make: all $(words $(1)) Debian packages present"; \
	fi
endef

all: build

deps:
	$(call install-missing,$(DEB_PACKAGES))

demo-deps:
	$(call install-missing,$(PROGRAM_PACKAGES))

fuzz-deps:
	$(call install-missing,$(FUZZ_PACKAGES))

package-deps:
	$(call install-missing,$(PACKAGE_PACKAGES))

# TESTS=OFF (make demo) configures without the tests and coart-bench, which need DEV_PACKAGES; every other target
# configures them back (a switch regenerates build.ninja, it recompiles nothing).
TESTS ?= ON
configure:
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DCOART_WERROR=$(WERROR) \
	  -DCOART_BUILD_TESTS=$(TESTS) -DCOART_BUILD_BENCH=$(TESTS) > $(BUILD_DIR).configure.log 2>&1 \
	  || { cat $(BUILD_DIR).configure.log; exit 1; }

# deps first: after `make demo` the packages of the tests are still missing.
build: deps
	@$(MAKE) --no-print-directory configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: deps
	@$(MAKE) --no-print-directory build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -LE soak

# Only what the demo runs: the two programs and the data they read (not the 29 test executables); with NO_GUI=1,
# which opens no studio, not the studio either (its widgets are a fifth of the build).
DEMO_TARGETS := coart coart-studio coart_data

demo: demo-deps
	@$(MAKE) --no-print-directory configure TESTS=OFF
	cmake --build $(BUILD_DIR) -j $(JOBS) --target $(if $(NO_GUI),$(filter-out coart-studio,$(DEMO_TARGETS)),$(DEMO_TARGETS))
	$(BUILD_DIR)/bin/coart demo --out $(DEMO_OUT)
	@if [ -z "$(NO_GUI)" ] && [ -n "$$DISPLAY" ]; then \
	  echo "opening the studio on $(DEMO_OUT)/demo.coart (NO_GUI=1 skips this)"; \
	  $(BUILD_DIR)/bin/coart-studio $(DEMO_OUT)/demo.coart & \
	fi

soak: deps
	@$(MAKE) --no-print-directory build
	cd $(BUILD_DIR) && ctest --output-on-failure -V -L soak

# The .deb (cmake/CoartPackage.cmake), then lintian: errors fail the target, warnings are shown. Configured like
# `make demo`, without the tests and coart-bench, so that only what the package installs is built (CPack builds
# `all` first); `make test` configures them back and builds them. The file's name has the version, which a
# checkout's revision changes with every commit: the older ones are removed first, so lintian checks this one.
package: demo-deps package-deps
	@$(MAKE) --no-print-directory configure TESTS=OFF
	cmake --build $(BUILD_DIR) -j $(JOBS)
	rm -f $(BUILD_DIR)/coart-studio_*.deb
	cd $(BUILD_DIR) && cpack -G DEB
	lintian --fail-on error $(BUILD_DIR)/coart-studio_*.deb

# Whole-process start-up, medians of several runs (docs/accuracy-and-benchmarks.md): app/bench/startup-times.sh.
startup: deps
	$(call install-missing,$(STARTUP_PACKAGES))
	@$(MAKE) --no-print-directory configure
	cmake --build $(BUILD_DIR) -j $(JOBS) --target $(DEMO_TARGETS)
	app/bench/startup-times.sh $(BUILD_DIR)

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

# ThreadSanitizer (GCC's): the tests in TSAN_TESTS and what they run (coart, coart-studio). A race ends its
# process with exit code 66 and is written to $(TSAN_DIR)/tsan-logs, printed here; any report fails the target.
tsan: deps
	@cmake -S . -B $(TSAN_DIR) -G Ninja $(SANITIZE_FLAGS) -DCOART_TSAN=ON -DCOART_WERROR=OFF \
	  > $(TSAN_DIR).configure.log 2>&1 || { cat $(TSAN_DIR).configure.log; exit 1; }
	cmake --build $(TSAN_DIR) -j $(JOBS) --target coart coart-studio $(TSAN_TESTS)
	@rm -rf $(TSAN_DIR)/tsan-logs; mkdir -p -m 1777 $(TSAN_DIR)/tsan-logs
	@cd $(TSAN_DIR) && { ctest --output-on-failure -j $(JOBS) -R '^($(subst $(eval) ,|,$(strip $(TSAN_TESTS))))$$'; \
	  echo $$? > ctest.rc; } 2>&1 | tee ctest.log; \
	  rc=$$(cat ctest.rc); reports=$$(ls tsan-logs); \
	  for f in $$reports; do echo "=== $(TSAN_DIR)/tsan-logs/$$f"; cat tsan-logs/$$f; done; \
	  if [ -n "$$reports" ]; then echo "make tsan: $$(echo $$reports | wc -w) reports"; exit 1; fi; \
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
	  $(TSAN_DIR) $(TSAN_DIR).configure.log \
	  $(FUZZ_DIR) $(FUZZ_DIR).configure.log
