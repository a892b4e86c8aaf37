# flexwing task runner. Every target builds .venv from environment.txt when it is missing or
# older than environment.txt / pyproject.toml, so each works as the first command on a fresh clone.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.flexwing-stamp
export PATH := $(abspath $(BIN)):$(PATH)
export PYDEVD_DISABLE_FILE_VALIDATION := 1

BOOK_FLAGS := -W -n --keep-going $(if $(CI),--all)
CACHE_KEY  := book/_build/.flexwing-source-hash

CHAPTERS := intro designs scaling rigid calibration spanwise chordwise stiffness tunnel central_claim coupled added_mass scorecard map derivations notes

CHAPTER_FILES  := $(CHAPTERS:%=book/%.md)
PKG_FILES      := $(wildcard flexwing/*.py flexwing/*/*.py data/*)
PREFILL_STAMP  := .flexwing-cache/.prefill-stamp
EXEC_STAMP     := book/_build/.execute-stamp
NOTEBOOK_STAMP := book/_notebooks/.stamp
AXE_VERSION    := 4.14.1
AXE_JS         := book/_build/axe/node_modules/axe-core/axe.min.js

.PHONY: env cache-check prefill execute book book-facts notebooks test test-py test-browser bench lint \
        clean help scorecard pdf perturb cpu-check

help:
	@echo "make book   build the book into book/_build/html (creates .venv if needed)"
	@echo "make test   run the test suite and the strict book build"
	@echo "make notebooks  write .ipynb copies of the chapters into book/_notebooks"
	@echo "make prefill  compute the expensive studies into the study cache (all cores)"
	@echo "make execute  run the changed chapters into the execution cache (one per core)"
	@echo "make test-browser  open every built page in headless Chromium (network off)"
	@echo "make pdf    the whole book as one PDF, book/_build/pdf/flexwing.pdf"
	@echo "make bench  time the simulators"
	@echo "make scorecard  rewrite data/scorecard.csv from the registry (review the diff)"
	@echo "make perturb  rerun the registry and the book under perturbed numerics; fail on a moved digit"
	@echo "make cpu-check  the scorecard with other CPU kernels (OpenBLAS, numba, numpy); must not change"
	@echo "make lint   ruff"
	@echo "make clean  remove build outputs (keeps .venv)"

env: $(STAMP)

# uv (pinned in environment.txt) installs the pinned set with parallel downloads and compiles the
# bytecode on all cores, several times faster than pip on a fresh machine (the kernels then start
# without compiling, even where PYTHONDONTWRITEBYTECODE is set); pip does it if uv cannot.
$(STAMP): environment.txt pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	{ $(BIN)/python -m pip install --quiet --disable-pip-version-check $$(grep -E '^uv==' environment.txt) \
	  && $(BIN)/uv pip install --quiet --compile-bytecode --python $(BIN)/python -r environment.txt; } \
	  || $(BIN)/python -m pip install --quiet --disable-pip-version-check -r environment.txt
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e . \
	  || $(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps -e .
	@touch $(STAMP)

# The book, fast and strict. `make book` runs four steps, each only when its inputs changed:
#   prefill   the expensive studies into the study cache (sweeps over all cores);
#   execute   the chapters whose code has no cached execution, one kernel per core, into
#             jupyter-cache (tools/execute_book.py); the build below then only reads the cache;
#   notebooks the .ipynb download of each changed chapter;
#   build     jupyter-book, strict (-W -n --keep-going), incremental; in CI (CI=true) and on a
#             fresh clone every page is read (--all).
# When the package, its data or the book's configuration change, the execution cache and
# Sphinx's saved state are dropped (cache-check), so no page shows numbers of older code.
cache-check: $(STAMP)
	@mkdir -p book/_build
	@h=$$(cat flexwing/*.py flexwing/*/*.py data/* book/_config.yml | sha256sum | cut -c1-16); \
	 if [ "$$(cat $(CACHE_KEY) 2>/dev/null)" != "$$h" ]; then \
	   rm -rf book/_build/.jupyter_cache book/_build/.doctrees; echo "$$h" > $(CACHE_KEY); fi

prefill: $(PREFILL_STAMP)

$(PREFILL_STAMP): $(STAMP) $(PKG_FILES)
	@$(BIN)/python -m compileall -q flexwing  # bytecode once, not in every kernel
	$(BIN)/python -m flexwing.prefill
	@mkdir -p $(dir $@) && touch $@

execute: cache-check $(EXEC_STAMP)

$(EXEC_STAMP): $(CHAPTER_FILES) $(PREFILL_STAMP) book/_config.yml tools/execute_book.py
	FLEXWING_BOOK_BUILD=1 $(BIN)/python tools/execute_book.py book $(CHAPTERS)
	@touch $@

# The chapters as notebooks for plain JupyterLab (tools/export_notebooks.py), rewritten only
# for the chapters that changed: before the build a placeholder (the book's download links copy
# the notebooks); after it, `resolve` writes them with every glue value, figure, table and
# equation number and citation filled in from the build, and fails on any role left raw.
notebooks: $(NOTEBOOK_STAMP)

$(NOTEBOOK_STAMP): $(CHAPTER_FILES) $(STAMP)
	@mkdir -p book/_notebooks
	$(BIN)/python tools/export_notebooks.py convert \
	  $(if $(filter $(STAMP),$?),$(CHAPTERS),$(patsubst book/%.md,%,$(filter book/%.md,$?)))
	@touch $@

# A failed strict build forgets Sphinx's saved state, so that the next build reads every page
# again and reports the same warnings instead of passing on a half-built book.
# The build runs only when one of its inputs is newer than the last build: a file of book/
# (sources, configuration, theme, extensions), the package, its data, the tools, the execution
# cache, or the facts the footer prints (commit, local changes, date; book-facts rewrites
# BOOK_FACTS when they change). Nothing changed, it takes no time instead of 10 s.
BOOK_STAMP  := book/_build/.book-stamp
BOOK_FACTS  := book/_build/.book-facts
BOOK_INPUTS := $(shell find book -path book/_build -prune -o -path book/_notebooks -prune \
                 -o -path book/_generated -prune -o -type f -print 2>/dev/null) \
               $(wildcard tools/*.py)

book: cache-check prefill execute notebooks book-facts $(BOOK_STAMP)

book-facts:
	@mkdir -p book/_build
	@f="$$(git rev-parse HEAD 2>/dev/null) $$(git status --porcelain --untracked-files=no \
	   2>/dev/null | sha256sum | cut -c1-16) $$(date -u +%F)"; \
	 [ "$$(cat $(BOOK_FACTS) 2>/dev/null)" = "$$f" ] || echo "$$f" > $(BOOK_FACTS)

$(BOOK_STAMP): $(BOOK_INPUTS) $(PKG_FILES) $(EXEC_STAMP) $(NOTEBOOK_STAMP) $(CACHE_KEY) \
               $(BOOK_FACTS)
	@$(BIN)/python tools/api_modules.py
	FLEXWING_BOOK_BUILD=1 $(BIN)/jupyter-book build book $(BOOK_FLAGS) \
	  || { rm -rf book/_build/.doctrees; exit 1; }
	@test -f book/_build/html/index.html
	$(BIN)/python tools/export_notebooks.py resolve $(CHAPTERS)
	@touch $@

# The whole book as one PDF (book/_build/pdf/flexwing.pdf): a title page and contents, then the
# built pages printed by headless Chromium after MathJax has typeset them, numbered through the
# book (tools/make_pdf.py); fails when the PDF's text layer lacks text of the HTML.
pdf: $(STAMP)
	@test -f book/_build/html/index.html || $(MAKE) book
	@command -v chromium >/dev/null 2>&1 || (apt-get update -qq && apt-get install -y -qq chromium)
	@command -v pdftotext >/dev/null 2>&1 || (apt-get update -qq && apt-get install -y -qq poppler-utils)
	$(BIN)/python tools/make_pdf.py book/_build/html book/_build/pdf/flexwing.pdf

# The studies are prefilled first, so that the tests read them instead of computing them alone.
test: lint prefill test-py book

test-py: $(STAMP)
	MPLBACKEND=Agg $(BIN)/python -m pytest -n auto

# Opens every page of the built book in headless Chromium (Debian's package, installed here
# when missing) with the network off, at 1400 px and at a phone's 390 px, and runs axe-core on
# each: any serious or critical accessibility finding, any phone-layout fault (clipped text,
# an equation or caption past its box, a table cell broken letter by letter) and a scorecard
# that does not filter, sort or fit fails (BROWSER_CHECK_STRICT=0 prints them as warnings);
# screenshots go to book/_build/screenshots. Then it prints the PDF of PDF_PAGES (the front
# page, a chapter of figures and equations, the scorecard and an API page, about a fifth of
# the book) with the title page and contents, and fails on any text of those pages' HTML that
# their PDF lacks or any table, figure or equation past the printed column (tools/make_pdf.py).
# The whole book (`make pdf`, about 400 pages) takes about five times as long (4 min 49 s with
# nice on a loaded two-core machine); `make test-browser PDF_PAGES=` prints all of it, as
# .ci/run does.
PDF_PAGES ?= intro,designs,spanwise,scorecard,api_registry
test-browser: $(STAMP) $(AXE_JS)
	@test -f book/_build/html/index.html || $(MAKE) book
	@command -v chromium >/dev/null 2>&1 || (apt-get update -qq && apt-get install -y -qq chromium)
	@command -v pdftotext >/dev/null 2>&1 || (apt-get update -qq && apt-get install -y -qq poppler-utils)
	AXE_JS=$(AXE_JS) $(BIN)/python tools/browser_check.py book/_build/html book/_build/screenshots
	PAGES=$(PDF_PAGES) $(BIN)/python tools/make_pdf.py book/_build/html book/_build/pdf/check.pdf

# axe-core, the accessibility rules the browser check runs on every page: npm's package, pinned,
# fetched at test time like Chromium (npm from Debian when missing).
$(AXE_JS):
	@command -v npm >/dev/null 2>&1 || (apt-get update -qq && apt-get install -y -qq npm)
	npm install --silent --no-audit --no-fund --prefix book/_build/axe axe-core@$(AXE_VERSION)
	@test -f $@ && touch $@

# The reviewed scorecard: a deliberate step whose diff shows every changed verdict and value.
scorecard: $(STAMP)
	MPLBACKEND=Agg $(BIN)/python -m flexwing.registry.claims data/scorecard.csv
	@git --no-pager diff --stat -- data/scorecard.csv 2>/dev/null || true

# The perturbation test (tools/perturb_check.py): the registry and every number the chapters
# glue into their pages, recomputed under each FLEXWING_PERTURB (flexwing/base/perturb.py:
# initial states moved by 1e-13, rtol changed by 3 %, every flight by LSODA), against the
# committed scorecard and the book's execution cache; fails when a printed digit or verdict moves.
perturb: prefill execute
	$(BIN)/python tools/perturb_check.py

# The second numerical configuration (tools/second_config.py): OpenBLAS's oldest x86-64 kernels,
# numba for a generic x86-64 CPU, numpy's SIMD dispatch off; data/scorecard.csv must not change.
cpu-check: $(STAMP)
	$(BIN)/python tools/second_config.py

bench: $(STAMP)
	$(BIN)/python -m flexwing.bench

lint: $(STAMP)
	$(BIN)/ruff check flexwing tests

clean:
	rm -rf book/_build .pytest_cache .flexwing-cache
