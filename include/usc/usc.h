#pragma once
// usc-testbed's public API in one header: what python/, bench/ and outside users include. After
// `cmake --install`, find_package(usc) and link usc::usc; see docs/architecture.md, "The public API".
#include "usc/agents.h"
#include "usc/cost_field.h"
#include "usc/envs.h"
#include "usc/kernels.h"
#include "usc/planning.h"
#include "usc/scenarios.h"
#include "usc/training.h"
#include "usc/video.h"
