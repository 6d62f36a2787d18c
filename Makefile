# Set-up and checks. `make demo` and `make test` work on a fresh machine:
# they create .venv and install the package with everything it needs.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
DOCS_STAMP := $(VENV)/.docs-installed

.PHONY: all install demo test lint docs bench clean browser

all: test

SHELL  := /bin/bash
# Quiet installs: no progress, no version nag; pip's "Location ... is ignored" warnings (a
# find-links folder this machine lacks) are dropped, its other messages and errors kept.
PIP    := $(BIN)/python -m pip --quiet --quiet --disable-pip-version-check --no-input
NOISE  := is ignored: it is either a non-existing path or lacks a specific scheme

$(STAMP): pyproject.toml
	@$(PYTHON) -m venv $(VENV)
	@set -o pipefail; $(PIP) install --upgrade pip 2>&1 | { grep -v "$(NOISE)" || true; } >&2
	@set -o pipefail; $(PIP) install -e '.[test]' 2>&1 | { grep -v "$(NOISE)" || true; } >&2
	@touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	@$(BIN)/eaoa plan paper-1 --method all --out demo-out

# The reference of docs/ as a static site in site/ (open site/index.html): strict, so a broken
# link, anchor or API reference fails; offline (no plugin or font fetches anything).
$(DOCS_STAMP): $(STAMP) pyproject.toml
	@set -o pipefail; $(PIP) install -e '.[docs]' 2>&1 | { grep -v "$(NOISE)" || true; } >&2
	@touch $(DOCS_STAMP)

docs: $(DOCS_STAMP)
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict

lint: $(STAMP)
	$(BIN)/ruff check src tests bench examples

# Debian's chromium for the map page tests (playwright drives it; it downloads no browser).
browser:
	command -v chromium >/dev/null || (apt-get update -qq && apt-get install -y -qq chromium)

test: lint browser
	MPLBACKEND=Agg $(BIN)/python -m pytest -q -n 2 --dist worksteal

bench: $(STAMP)
	$(BIN)/python bench/run.py

clean:
	rm -rf $(VENV) demo-out site .pytest_cache .ruff_cache
