# Two entry points on a fresh machine: `make demo` and `make test`. Both idempotent.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
SAMPLE := datasets/sample/sample.h5
# make demo labels a working copy, so the committed sample stays as it was made.
DEMO_STORE := .demo/sample.h5
PORT ?= 8080
# pytest workers (pytest-xdist), one test file each at a time, the browser tests all on one
# (tests/conftest.py): much of the suite waits on a browser or a subprocess, so two keep a 2-core
# machine busy. TEST_JOBS=0 runs in one process.
TEST_JOBS ?= 2
ANNOTATOR ?= demo

.PHONY: install demo test bench chromium sample detector detector-negatives clean vr

$(STAMP): pyproject.toml Makefile
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --upgrade --quiet pip
	# The CPU wheel of torch first: an unpinned torch would pull a multi-GB CUDA build.
	$(BIN)/pip install --quiet torch==2.13.0
	$(BIN)/pip install --quiet -e '.[dev,onnx]'
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	@test -f $(DEMO_STORE) || { mkdir -p $(dir $(DEMO_STORE)) && \
	  cp -r $(SAMPLE) $(SAMPLE).journal $(basename $(SAMPLE)).frames $(dir $(DEMO_STORE)) && \
	  echo "demo labels go to $(DEMO_STORE) (rm -r $(dir $(DEMO_STORE)) to start over)"; }
	$(BIN)/annotator serve $(DEMO_STORE) --annotator $(ANNOTATOR) --port $(PORT)

# Debian's chromium for the browser tests; never a downloaded browser.
chromium:
	@command -v /usr/bin/chromium >/dev/null 2>&1 || { \
	  echo "installing Debian chromium for the browser tests"; \
	  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null) \
	  || echo "WARNING: could not install chromium; browser tests will skip"; }

# The VR page's npm packages (three, esbuild; iwer for the emulated-headset tests), from package-lock.json.
NPM_STAMP := node_modules/.installed
$(NPM_STAMP): package.json package-lock.json
	@if command -v npm >/dev/null 2>&1; then npm ci --no-audit --no-fund --loglevel=error && touch $(NPM_STAMP); \
	else echo "WARNING: npm is missing; the VR browser tests will skip"; fi

# Rebuild the VR page (annotator/app/vr/static/vr.js, committed) from annotator/app/vr/src/.
vr: $(NPM_STAMP)
	npm run --silent build

# Then the tests marked numerics once more with torch, numpy and their BLAS at their portable
# baseline kernels (tests/numerics_margins.py BASELINE): a result that hangs on the CPU fails here
# on any machine, not only on one unlike this.
test: $(STAMP) chromium $(NPM_STAMP)
	# pytest exits 5 when it collected no test: that is a failure here.
	$(BIN)/python -m pytest -q -n $(TEST_JOBS) --dist loadgroup --no-loadscope-reorder --durations=15; rc=$$?; \
	if [ $$rc -eq 5 ]; then echo "no tests were collected"; exit 1; fi; [ $$rc -eq 0 ] || exit $$rc
	@echo "== the numerics tests again, at the portable baseline kernels"
	$(BIN)/python tests/numerics_margins.py --baseline-pass --jobs $(or $(filter-out 0,$(TEST_JOBS)),1)

# The speed and memory targets (minutes). The training studies (benchmarks/cv_real_ears.py,
# benchmarks/study_synth_paper.py) take much longer and are run by hand; see docs/model.md.
bench: $(STAMP)
	@for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

sample: $(STAMP)
	$(BIN)/annotator synth --preset sample --out $(SAMPLE) --overwrite

# The committed ear detector (docs/detector.md): trained on 40 synthetic animals (dataset seed 0;
# the sample store's animals and the evaluation's seed-1 animals are others; partly visible
# ears are ROIs without a reference, left out of the training; seed 2: the best of seeds 0-2 on
# 10 validation animals of dataset seed 2, docs/detector.md), the heat-map network and then its
# 3D second stage. Training on CPU is deterministic on one machine, not across CPUs: the
# committed run's heat-map network is the one trained 2026-12-22; its second stage was trained
# on it with `train-detector ... --heat-from datasets/detector` (docs/detector.md, Results).
DETECTOR := datasets/detector
detector: $(STAMP)
	mkdir -p runs/detector-data
	$(BIN)/annotator synth --preset none --n-animals 40 --partial-ears 20 --out runs/detector-data/train40.h5 --overwrite
	$(BIN)/annotator train-detector runs/detector-data/train40.h5 --out $(DETECTOR) --rois references --seed 2 --overwrite
	rm -f $(DETECTOR)/loss.png

# Real organized frames without ears (datasets/detector-negatives.txt): "train" ones for
# train-detector --negatives, "val" ones to choose a recipe on (benchmarks/detect_val.py --empty);
# tried and not kept (docs/detector.md, "Real frames without ears").
# By hand, never in CI (it reaches github.com, and the tests never need the frames): into
# $(NEG_DIR)/train and $(NEG_DIR)/val, checked against their sha256.
NEG_DIR := runs/detector-data/negatives
NEG_LIST := datasets/detector-negatives.txt
detector-negatives:
	mkdir -p $(NEG_DIR)/train $(NEG_DIR)/val
	@awk '!/^#/' $(NEG_LIST) | while read -r sum set name url; do \
	  test -f $(NEG_DIR)/$$set/$$name || curl -fsSL -o $(NEG_DIR)/$$set/$$name "$$url" || exit 1; \
	  echo "$$sum  $(NEG_DIR)/$$set/$$name"; done | sha256sum -c --quiet --strict

clean:
	rm -rf $(VENV) .pytest_cache build *.egg-info
