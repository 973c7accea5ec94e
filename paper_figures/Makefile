# Regenerates the paper's figures and tables from a results folder:
#   make -C paper_figures RESULTS=../out/quick-sweeps [OUT=...] [ONLY=fig11,table1]
#   make -C paper_figures test          # the scripts on a synthetic results folder
#   make -C paper_figures check RESULTS=...   # every figure there, valid PNG + PDF
# Same as `omtscan figures RESULTS`. Uses Debian's Python (matplotlib, numpy, pandas).
PYTHON ?= /usr/bin/python3
RESULTS ?=
OUT ?=
ONLY ?=
HERE := $(dir $(abspath $(lastword $(MAKEFILE_LIST))))

.PHONY: all check test list
all:
	@test -n "$(RESULTS)" || { echo "usage: make -C paper_figures RESULTS=DIR"; exit 2; }
	$(PYTHON) $(HERE)make_all.py $(abspath $(RESULTS)) $(if $(OUT),--out $(abspath $(OUT))) $(if $(ONLY),--only $(ONLY))

check:
	@test -n "$(RESULTS)" || { echo "usage: make -C paper_figures check RESULTS=DIR"; exit 2; }
	$(PYTHON) $(HERE)check_outputs.py $(if $(OUT),$(abspath $(OUT)),$(abspath $(RESULTS))/figures)

test:
	$(PYTHON) $(HERE)tests/test_synthetic.py $(or $(WORK),/tmp/omtscan_figures_synthetic)

list:
	@$(PYTHON) $(HERE)make_all.py --list .
