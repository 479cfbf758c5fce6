#include "vehicle/driver_aids.h"

#include <algorithm>
#include <cmath>

#include "core/assert.h"
#include "core/math.h"

namespace apex {
namespace {

// A controller's clock over an interval h: integrate(seg) for each piece between control instants, decide(fresh)
// at each instant passed, fresh being false for the second and later instants of the same interval (the sim
// supplies one sample per step). The pieces sum to h; the clock restarts at each instant, so rounding does not
// accumulate (an instant reached within 1e-9 of a period counts as reached: no sliver is left for the next step).
template <class Integrate, class Decide>
void run_clock(double& clock, double period, double h, Integrate integrate, Decide decide) {
  APEX_ASSERT(period > 0.0 && h >= 0.0);
  double left = h;
  bool fresh = true;
  while (left > 0.0) {
    const double seg = std::min(left, std::max(period - clock, 0.0));
    integrate(seg);
    clock += seg;
    left -= seg;
    if (clock >= period * (1.0 - 1e-9)) {
      clock = 0.0;
      decide(fresh);
      fresh = false;
    }
  }
}

// Moves x at `rate` for seg [s] towards `bound` (above x for rate > 0, below for rate < 0), stopping there;
// returns the integral of x over the piece.
double ramp(double& x, double rate, double bound, double seg) {
  if (rate == 0.0 || x == bound) return x * seg;
  const double t_hit = (bound - x) / rate;  // >= 0
  if (t_hit >= seg) {
    const double x1 = x + rate * seg;
    const double area = 0.5 * (x + x1) * seg;
    x = x1;
    return area;
  }
  const double area = 0.5 * (x + bound) * t_hit + bound * (seg - t_hit);
  x = bound;
  return area;
}

// One ABS channel's modulator over a piece of seg [s] in its phase; returns its integral.
double move_modulator(const AbsParams& p, AbsChannelState& c, double seg) {
  switch (c.phase) {
    case AbsPhase::kDump: return ramp(c.modulator, -p.release_rate, 0.0, seg);
    case AbsPhase::kHold: return c.modulator * seg;
    case AbsPhase::kBuild: {
      // Fast up to the knee (the share of the last lock level), then the slow probe towards full pressure.
      const double knee = p.rebuild_fraction * c.lock_level;
      double area = 0.0;
      if (c.modulator < knee) {
        const double t = std::min(seg, (knee - c.modulator) / p.apply_rate);
        area += ramp(c.modulator, p.apply_rate, knee, t);
        seg -= t;
      }
      return seg > 0.0 ? area + ramp(c.modulator, p.probe_rate, 1.0, seg) : area;
    }
  }
  return c.modulator * seg;
}

}  // namespace

double aid_slip_ratio(double v_roll, double vx, double floor) {
  return (v_roll - vx) / std::max(std::fabs(vx), floor);
}

std::array<double, kNumWheels> abs_step(const AbsParams& p, AbsState& s, const AbsInputs& in, double h) {
  std::array<double, kNumWheels> mean;
  mean.fill(1.0);
  if (!p.enabled || h <= 0.0) return mean;
  std::array<double, kNumWheels> area{};
  const auto integrate = [&](double seg) {
    for (int i = 0; i < kNumWheels; ++i) {
      area[i] += s.holding ? s.channel[i].modulator * seg : move_modulator(p, s.channel[i], seg);
    }
  };
  const auto decide = [&](bool fresh) {
    s.holding = !fresh;  // no new sample since the last instant: no new information, every valve shut
    if (s.holding) return;
    const bool regulate = in.pedal && in.speed >= p.min_speed;
    for (int i = 0; i < kNumWheels; ++i) {
      AbsChannelState& c = s.channel[i];
      if (!regulate) {
        c = AbsChannelState{};  // stands aside: the driver's pressure straight through
        continue;
      }
      const double slip = in.slip[i];
      if (slip < -p.release_slip) {
        const bool locking = !(c.last_slip < -p.release_slip);  // just passed the threshold
        if (locking) c.lock_level = c.modulator;
        // Past the threshold: dump, unless the wheel is already spinning back up (its slip is recovering since
        // the last sample), when holding the pressure that lets it recover avoids dumping far too deep.
        c.phase = locking || !(slip > c.last_slip) ? AbsPhase::kDump : AbsPhase::kHold;
        c.active = true;
      } else if (slip > -p.reapply_slip) {
        if (c.modulator >= 1.0) c.active = false;  // full pressure and the wheel stable: not regulating
        c.phase = AbsPhase::kBuild;
      } else if (c.active) {
        c.phase = AbsPhase::kHold;  // inside the band: keep the pressure that holds the wheel there
      }
      c.last_slip = slip;
    }
  };
  run_clock(s.clock, p.control_period, h, integrate, decide);
  for (int i = 0; i < kNumWheels; ++i) mean[i] = area[i] / h;
  return mean;
}

double traction_control_step(const TractionControlParams& p, TractionControlState& s, double drive_slip,
                             bool throttle, double h) {
  if (!p.enabled || h <= 0.0) return 1.0;
  double area = 0.0;
  const auto integrate = [&](double seg) {
    area += s.holding ? s.throttle_factor * seg : ramp(s.throttle_factor, s.rate, s.rate < 0.0 ? 0.0 : 1.0, seg);
  };
  const auto decide = [&](bool fresh) {
    if (!throttle) {
      s = TractionControlState{};  // throttle closed: nothing to hold back (the clock is at 0 here)
      return;
    }
    s.holding = !fresh;  // no new sample since the last instant: hold the throttle where it is
    if (!fresh) return;
    // Rate proportional to the slip error, saturating at the cut and restore rates one slip_band away; above the
    // target but with the slip already falling since the last sample, hold (the cut made so far is working).
    const double e = clamp((drive_slip - p.slip_target) / p.slip_band, -1.0, 1.0);
    const bool recovering = drive_slip < s.last_slip;
    s.rate = e > 0.0 ? (recovering ? 0.0 : -e * p.cut_rate) : -e * p.restore_rate;
    s.last_slip = drive_slip;
  };
  run_clock(s.clock, p.control_period, h, integrate, decide);
  s.active = s.throttle_factor < 1.0;
  return area / h;
}

}  // namespace apex
