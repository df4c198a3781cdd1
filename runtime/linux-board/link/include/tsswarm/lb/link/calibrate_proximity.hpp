#pragma once
// The proximity calibration procedure (tsswarm-calibrate-proximity): 9 steps,
// each printed as an instruction; the operator confirms when ready.
//   1   no obstacle within ~10 cm: all 8 no_obstacle levels
//   2-9 a white obstacle touching sensor i: contact level of sensor i
// Each level is the mean of `samples` SENSOR frames that measured proximity,
// after `settle` frames are skipped. The link keeps running (sense/act with
// the wheels at 0) while the operator is busy, so the firmware never sees a
// stale session.
#include <functional>
#include <string>

#include "tsswarm/lb/link/epuck_link_client.hpp"
#include "tsswarm/lb/link/proximity_calibration.hpp"

namespace tsswarm::lb {

struct ProximityCalibrationRun {
  int samples = 20;         // frames averaged per step (2 s at 100 ms)
  int settle = 2;           // frames skipped after each confirmation
  int wait_ms = 300;        // sense() wait per step
  int max_missed = 20;      // consecutive steps without a measuring frame -> error
  long max_wait_steps = 0;  // steps to wait for the operator; 0 = for ever
};

struct CalibrationOperator {
  std::function<void(const std::string&)> say;  // an instruction or a result line
  // Polled once per link step while waiting: true = the operator is ready.
  // `step` is 1..9.
  std::function<bool(int step)> ready;
};

// The client must be connected with listen_steps = 0 (proximity measured
// every period). Throws std::runtime_error (with the link's last error when
// the link degrades, or naming the sensor whose contact level is too low).
ProximityCalibration calibrate_proximity(EpuckLinkClient& link, const ProximityCalibrationRun& run,
                                         const CalibrationOperator& op);

}  // namespace tsswarm::lb
