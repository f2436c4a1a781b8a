# EKF-DQN navigation stack. `make run` trains, `make test` checks everything.
SHELL := /bin/bash
# Debian's python3 (rospy, torch, cv2) must win over any other python3 on PATH.
export PATH := /usr/bin:$(PATH)

WS := catkin_ws
CATKIN_ARGS := -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release \
	-DCMAKE_CXX_FLAGS="-Wall -Wextra -Werror"
JOBS ?= 2
# make run ALGO=dqn SEED=3 EPISODES=50 RUN=name RECORD=1 TASK=paper OVERWRITE=1
# (empty = run.sh's defaults). The recipe passes each one single-quoted (`q`), so a value
# with spaces or shell characters reaches run.sh as it was given and is refused there by
# name; run.sh's exit code becomes make's 2 ("make: *** [Makefile:NN: run] Error C").
q = '$(subst ','\'',$(1))'
ALGO ?=
TASK ?=
SEED ?=
EPISODES ?=
RUN ?=
RECORD ?=
OVERWRITE ?=

.PHONY: deps build test run study reproduce reproduce-paper safety-scenario bench lint clean

deps:
	scripts/install_deps.sh

build: deps
	cd $(WS) && catkin_make $(CATKIN_ARGS) -j$(JOBS)

test: build
	scripts/run_tests.sh

run: build
	ALGO=$(call q,$(ALGO)) TASK=$(call q,$(TASK)) SEED=$(call q,$(SEED)) \
	  EPISODES=$(call q,$(EPISODES)) RUN=$(call q,$(RUN)) RECORD=$(call q,$(RECORD)) \
	  OVERWRITE=$(call q,$(OVERWRITE)) scripts/run.sh

# The learning study (docs/results/learning_study.md) and the paper's Table 2 experiment
# (docs/results/reproduce.md): every run through the whole stack, N at a time, resumable.
N ?= $(shell nproc)
study: build
	scripts/sweep.sh config/experiments/study.yaml $(N) study_report.py

reproduce: build
	scripts/sweep.sh config/experiments/reproduce.yaml $(N) reproduce_report.py

# The same experiment with the paper's literal configurations (docs/results/paper_config/).
reproduce-paper: build
	scripts/sweep.sh config/experiments/reproduce_paper.yaml $(N) reproduce_report.py

# The safety scenario suite (config/scenarios/, config/experiments/safety_suite.yaml): every
# scenario with the safety node off and on, N graphs at a time, resumable:
# docs/results/safety_suite.md.
safety-scenario: build
	source $(WS)/devel/setup.bash && /usr/bin/python3 scripts/safety_suite.py --jobs "$(N)"

bench: build
	scripts/bench.sh

lint:
	scripts/lint.py

clean:
	rm -rf $(WS)/build $(WS)/devel
