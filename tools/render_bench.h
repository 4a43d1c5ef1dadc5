#pragma once

#include "scenarios/spec.h"

namespace followsim::tools {

// Stereo pairs per second of the colour renders alone: both images of the scenario's scene as
// it plays (people walking, robot standing), `frames` ticks; only the render calls are timed.
double renderOnlyPairsPerSecond(const ScenarioSpec& spec, int frames);

}  // namespace followsim::tools
