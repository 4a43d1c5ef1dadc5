#pragma once
// The render-only baseline the benchmarks (`bench`, `dataset --bench`) compare the loop with.

#include <vector>

#include "scenarios/spec/spec.h"

namespace followsim {

// Stereo pairs per second of the colour renders alone: both images of the scenario's scene as
// it plays (people walking, robot standing), `frames` ticks; only the render calls are timed.
double renderOnlyPairsPerSecond(const ScenarioSpec& spec, int frames);

// `spec` with only its first `count` people: the listed ones first, then crowd walkers. Throws
// std::invalid_argument when count is below 1 or above the people and walkers the scenario has.
ScenarioSpec withPeopleCount(const ScenarioSpec& spec, int count);

// Milliseconds per camera tick of the social force model moving every person of `spec` (its
// listed people made reactive, its crowd as spawned), over `frames` ticks, the robot standing at
// its start: ReactivePeople's steps alone, as World::advanceTo makes them (kStepS apart).
double socialForceMsPerTick(const ScenarioSpec& spec, int frames);

// Mean of per-tick stage times (0 for none), as the benchmarks print them.
double meanOf(const std::vector<double>& v);

}  // namespace followsim
