#pragma once
// usc-testbed's public API, level design: the level report (free space, zero-cost paths, clearance, the
// random floor) and the oracle that plans on the exact field and drives the car along it. docs/scenarios.md.
#include "testbed/planning/level_report.h"
#include "testbed/planning/oracle.h"
#include "testbed/planning/oracle_episodes.h"
