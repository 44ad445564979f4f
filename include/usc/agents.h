#pragma once
// usc-testbed's public API, agents: the Agent interface, the five agents' settings and make_agent.
// docs/agents.md.
#include "agents/agent.h"
#include "agents/agent_config.h"
