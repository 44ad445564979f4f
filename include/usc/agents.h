#pragma once
// usc-testbed's public API, agents: the Agent interface, the five agents' settings and make_agent, and the
// actor-critic core they share.
// docs/agents.md.
#include "agents/agent.h"
#include "agents/agent_config.h"
#include "agents/actor_critic_agent.h"
