# Partial pre-integration volume rendering for VTK/ParaView.
#   make demo   install what is missing, build, render the default scene, print figures
#   make test   install what is missing, build, run every test
#   make bench  the full benchmark (build/bench/results.json, results.md, plots)
#   make package  build/paraview-partialpreintegration_<version>_amd64.deb (the ParaView plugin)
#   make pack   ppi-render and the libraries a machine without ParaView needs (README, "Headless")
BUILD      ?= build
PYTHON     := /usr/bin/python3
CMAKE_ARGS ?=
XVFB       := xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"
APT_PACKAGES := paraview paraview-dev python3-paraview mpi-default-dev libutfcpp-dev \
  libglew-dev liblz4-dev libdouble-conversion-dev libtiff-dev libglm-dev libosmesa6-dev \
  libegl-dev libgl1-mesa-dri xvfb xauth cmake ninja-build g++ python3-numpy python3-matplotlib \
  dpkg-dev clang-format
PPI_DATA   ?= $(CURDIR)/../shared/data
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all deps build test test-sanitize demo bench bench-quick bench-paraview clean pack pack-check package format

all: build

deps:
	@missing=$$(for p in $(APT_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null \
	  | grep -q "install ok installed" || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing: $$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

$(BUILD)/build.ninja:
	cmake -S . -B $(BUILD) -G Ninja -DPython3_EXECUTABLE=$(PYTHON) $(CMAKE_ARGS)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD)

test: build
	cd $(BUILD) && $(XVFB) ctest --output-on-failure
	$(MAKE) test-sanitize

# The suite again in an AddressSanitizer + UndefinedBehaviorSanitizer build:
# the VTK-free core tests and the C++ rendering tests (Mesa's own leaks are
# not ours: leak detection is off; any ASan/UBSan report fails the test).
SAN_ENV := ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
test-sanitize: deps
	cmake -S . -B $(BUILD)-sanitize -G Ninja -DPython3_EXECUTABLE=$(PYTHON) -DPPI_SANITIZE=ON \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPPI_WITH_PARAVIEW=OFF $(CMAKE_ARGS)
	cmake --build $(BUILD)-sanitize --target TestPsiCore TestReferenceQuadrature TestPieceOrder TestParallelPasses TestOverlap PPIRenderTests
	cd $(BUILD)-sanitize && $(SAN_ENV) $(XVFB) ctest --output-on-failure -L "core|render" -LE "python|ppi-render"

demo: build
	. $(BUILD)/env.sh && PYTHONPATH=$$PYTHONPATH:$(CURDIR)/Testing/Python \
	  $(XVFB) $(PYTHON) Benchmarks/demo.py $(BUILD)/demo

bench: build
	. $(BUILD)/env.sh && PYTHONPATH=$$PYTHONPATH:$(CURDIR)/Testing/Python \
	  $(XVFB) $(PYTHON) Benchmarks/bench.py --out $(BUILD)/bench

bench-quick: build
	. $(BUILD)/env.sh && PYTHONPATH=$$PYTHONPATH:$(CURDIR)/Testing/Python \
	  $(XVFB) $(PYTHON) Benchmarks/bench.py --quick --out $(BUILD)/bench-quick

# PACK_OPTIONS: --readers (PLOT3D, Exodus II), --mesa (llvmpipe for machines without a GPU driver)
PACK_OPTIONS ?= --readers
PACK         ?= $(BUILD)/ppi-render-runtime.tar.xz
pack: build
	Tools/pack-runtime.sh $(PACK_OPTIONS) $(BUILD) $(PACK)

pack-check: pack
	Tools/pack-runtime.sh --check $(PACK) $(PPI_DATA)/spx.inp

clean:
	rm -rf $(BUILD)

# the ParaView plugin as a Debian package (docs/paraview.md, "Debian package")
package: build
	cd $(BUILD) && cpack -G DEB

# VTK's .clang-format on every C++ source
format: deps
	git ls-files '*.cxx' '*.h' | xargs clang-format -i

# still and interactive (LOD) frame times in ParaView (needs ../shared/data for Blunt Fin)
bench-paraview: build
	. $(BUILD)/env.sh && PYTHONPATH=$$PYTHONPATH:$(CURDIR)/Testing/Python:$(CURDIR)/Testing/ParaView \
	  $(XVFB) pvpython Benchmarks/bench_paraview.py \
	  "$${PV_PLUGIN_PATH%%:*}/PartialPreIntegration.so" $(CURDIR)/../shared/data
