#pragma once
// usc-testbed's public API, training: configs (the embedded default, files, --set), new and resumed runs,
// evaluation of a run folder. docs/training.md.
#include "train/config/run_config.h"
#include "train/evaluate.h"
#include "train/run_setup.h"
