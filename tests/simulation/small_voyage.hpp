// A small valid voyage file, shared by the voyage reader's unit tests and the simulate command's tests:
// the hostile cases of both break one thing at a time.
#pragma once

#include <nlohmann/json.hpp>

namespace binnacle::testing {

/// Two five-minute legs (090° then 180°, turning to starboard) at 12 kn from 54°30'N 18.9°E on
/// 2026-06-01 04:00 UTC, with a compass at 10 Hz, a gyro of 0.5° error, a rate-of-turn sensor and GNSS.
inline nlohmann::json small_voyage() {
    return nlohmann::json::parse(R"({
      "name": "test",
      "ship": {"a": -0.05, "e": -0.09, "d": 0.01, "b": 0.004, "P": 300, "Q": -200},
      "start": {"time": "2026-06-01T04:00:00Z", "lat": "54°30'N", "lon": 18.9},
      "legs": [{"course_deg": 90, "speed_kn": 12, "duration_s": 300},
               {"course_deg": "180", "speed_kn": 12, "duration_min": 5, "turn": "starboard"}],
      "sensors": {"compass": {"rate_hz": 10}, "gyro": {"error_deg": 0.5}, "rot": {}, "gnss": true}
    })");
}

}  // namespace binnacle::testing
