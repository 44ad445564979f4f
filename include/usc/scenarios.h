#pragma once
// usc-testbed's public API, scenarios: scenario files (load, validate, the built-in levels) and placement.
// docs/scenarios.md.
#include "scenarios/placement.h"
#include "scenarios/scenario.h"
#include "scenarios/scenario_loader.h"
