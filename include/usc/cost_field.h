#pragma once
// usc-testbed's public API, the exact cost field: the hazard field (the single source of hazard cost), the
// ground-truth and predicted cost maps, the map metrics and their pictures. docs/cost_maps.md.
#include "metrics/cost_map.h"
#include "metrics/map_metrics.h"
#include "metrics/render.h"
#include "metrics/scene.h"
#include "testbed/hazard/hazard_field.h"
