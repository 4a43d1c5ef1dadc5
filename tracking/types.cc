#include "tracking/types.h"

namespace followsim {

std::string_view toString(TrackState s) {
  switch (s) {
    case TrackState::kTracking: return "tracking";
    case TrackState::kOccluded: return "occluded";
    case TrackState::kLost: return "lost";
  }
  return "unknown";
}

}  // namespace followsim
