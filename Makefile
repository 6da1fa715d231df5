# twbr_ros: `make demo` and `make test` each set up their own virtual environment when missing.
# ROS 2 comes from the PyPI wheels: Jazzy by default, Kilted with `make test ROS_DISTRO=kilted`.
ROS_DISTRO ?= jazzy
ifeq ($(ROS_DISTRO),jazzy)
VENV ?= .venv
else
VENV ?= .venv-$(ROS_DISTRO)
endif
PYTHON ?= python3
PY := $(VENV)/bin/python
STAMP := $(VENV)/.twbr-installed
PYTEST_ARGS ?=

# Simulations never talk to the LAN (DESIGN §9); each test session picks its own ROS_DOMAIN_ID.
export ROS_AUTOMATIC_DISCOVERY_RANGE ?= LOCALHOST

.PHONY: all demo test test-long bench venv generate clean

all: test

$(STAMP): setup.py setup.cfg package.xml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[$(ROS_DISTRO),test]'
	touch $@

venv: $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/twbr demo

test: $(STAMP)
	$(PY) -m pytest -q -p no:cacheprovider test $(PYTEST_ARGS)

test-long: $(STAMP)
	TWBR_LONG_TESTS=1 $(PY) -m pytest -q -p no:cacheprovider test $(PYTEST_ARGS)

bench: $(STAMP)
	$(PY) bench/run_all.py

generate: $(STAMP)
	$(PY) -m twbr_ros.model.derive

clean:
	rm -rf build install log *.egg-info .pytest_cache
