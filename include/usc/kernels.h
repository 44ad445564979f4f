#pragma once
// usc-testbed's public API, numeric kernels: the GEMM every network layer runs on and the Gram-trick
// influence of USC's refinement. Public so that benchmarks and users who build on the agents time and reuse
// exactly what the agents run. docs/agents.md.
#include "agents/nn/gemm.h"
#include "agents/nn/influence.h"
