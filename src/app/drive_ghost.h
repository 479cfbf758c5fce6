// The ghost in apex drive's practice and time trial: the best valid lap on this car and track (by content hash, as
// the lap database keys them; apex drive and apex run --driver lap keep their laps' samples) drives again as a
// translucent car with no collision. It starts when the driver
// crosses the start/finish line, goes by the time since that crossing, restarts at each new lap, and is replaced
// (in the window and in the database) when the driver sets a faster valid lap. Its lap time is the recorded one.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "app/lap_recorder.h"
#include "sim/ghost.h"

namespace apex {

class DriveGhost {
 public:
  /// Loads the ghost kept for car `car` of `laps` (a recorder of this session; null, or one not recording: the
  /// session's own laps only). A stored ghost that does not decode is skipped with a warning.
  DriveGhost(LapRecorder* laps, int car);

  /// After each step, with the driver's snapshots before and after it and the lap timer; `lap_id` is the database
  /// id of the lap this step completed (LapRecorder::lap), 0 when none or not recorded. A valid lap faster than the
  /// ghost becomes the ghost (and is stored); returns true when that happened.
  bool after_step(const SimSnapshot& prev, const SimSnapshot& cur, const LapTimer& timer, int64_t lap_id);
  /// The ghost's pose at simulation time t [s]: at the driver's time since the last crossing of the start/finish
  /// line; none without a ghost, before the first crossing (on the out-lap, or on the grid of a standing start with
  /// the line still ahead), after a reset until the next crossing, or once the ghost has finished its lap.
  std::optional<GhostSample> at(double t) const;

  bool has_ghost() const { return !lap_.empty(); }
  const GhostLap& lap() const { return lap_; }
  /// "ghost: 1:58.312 (best on this car and track)", or "" without one.
  std::string label() const;

 private:
  LapRecorder* laps_;
  GhostRecorder recorder_;
  GhostLap lap_;
  std::optional<double> start_;  ///< [s] simulation time of the driver's last crossing
  size_t laps_seen_ = 0;
  bool was_timing_ = false, was_before_line_ = true;
  bool stored_ = false;  ///< the ghost came from the database (else it is this session's)
};

}  // namespace apex
