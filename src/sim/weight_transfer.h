// Weight-transfer analysis: each tire's load split into static, aerodynamic, longitudinal transfer and lateral
// transfer by axle, the lateral part further into what the springs, the anti-roll bar and the rest (geometric:
// joints, unsprung mass, dampers) carry; and the steady-state closed form of the same parts.
//
// Simulated parts of a snapshot (per wheel i on axle a, left/right l/r):
//   static S_i = m g x axle fraction / 2, aero A_i = axle downforce v^2 / 2, D_i = Fz_i - S_i - A_i,
//   longitudinal = (D_l + D_r) / 2 (also holds heave), lateral = +-(D_l - D_r) / 2 (+ on the left),
//   springs = +-(F_spring,l - F_spring,r) / 2 with F_spring = k travel (+ bump stop), ARB = the bar's force on the
//   wheel, geometric = lateral - springs - ARB. The parts add up to Fz exactly.
// Closed form (steady state, accelerations ax, ay in the vehicle frame):
//   longitudinal front = -m h ax / L / 2 per wheel (rear +), h the whole car's CG height;
//   lateral per wheel on axle a: springs M K_s,a / K / t_a, ARB M K_arb,a / K / t_a with the sprung roll moment
//   M = m_s h_s ay about the ground (the Hinge-2 wheel slides along its strut and stays in the body's plane, so
//   the roll centre is at the ground), roll stiffness K_s,a = k_a t_a^2 / 2, K = sum of all;
//   geometric = 2 m_u r ay / t_a (each unsprung mass's own transfer).
//   The wheels' own roll moments on the car, measured in the snapshot, join M: the tires' overturning couples Mx
//   (a Magic Formula tire's load centre moves sideways with Fy and camber) and the spinning wheels' gyroscopic
//   moments; both reach the body through the joints and are shared by roll stiffness like the inertial moment.
#pragma once
#include <array>
#include <vector>

#include "core/frame.h"
#include "vehicle/car_params.h"

namespace apex {

struct SimSnapshot;

struct WheelLoadParts {
  double total = 0.0;         ///< [N] the tire's load (simulated) or the sum of the parts (closed form)
  double static_load = 0.0;   ///< [N]
  double aero = 0.0;          ///< [N]
  double longitudinal = 0.0;  ///< [N] pitch transfer (and heave)
  double lateral = 0.0;       ///< [N] roll transfer on this axle = springs + arb + geometric
  double springs = 0.0;       ///< [N]
  double arb = 0.0;           ///< [N]
  double geometric = 0.0;     ///< [N] joints, unsprung mass, dampers
  WheelLoadParts& operator+=(const WheelLoadParts& o);
  WheelLoadParts operator*(double s) const;
};
using LoadParts = std::array<WheelLoadParts, kNumWheels>;

class WeightTransfer {
 public:
  explicit WeightTransfer(const CarParams& car);
  LoadParts simulated(const SimSnapshot& s) const;
  /// Steady state at vehicle-frame accelerations ax, ay [m/s^2] and forward speed vx [m/s], with the wheels' roll
  /// moments wheel_roll_moment [N m] about the car's forward axis (tire Mx + gyroscopic; 0 for a point contact).
  LoadParts closed_form(double ax, double ay, double vx, double wheel_roll_moment = 0.0) const;
  /// The wheels' roll moments of a snapshot [N m] about the car's forward axis: sum of tire Mx and gyroscopic.
  static double wheel_roll_moment(const SimSnapshot& s);
  double cg_height() const { return h_; }  ///< [m] whole car, wheels included

 private:
  double spring_force(int wheel, double travel) const;
  const CarParams& car_;
  double h_ = 0.0, m_s_ = 0.0, h_s_ = 0.0;
  std::array<double, kNumWheels> static_{};
};

/// Records the decomposition every step (an observer of a maneuver) and finds the steadiest peak of the run.
class WeightTransferRecorder {
 public:
  explicit WeightTransferRecorder(const CarParams& car) : wt_(car) {}
  /// Decomposes and keeps this step's loads.
  void record(const SimSnapshot& s);
  struct Window {
    bool ok = false;
    double t0 = 0, t1 = 0, ax = 0, ay = 0, vx = 0;  ///< [s], [m/s^2], [m/s] means over the window
    double wheel_roll_moment = 0;                    ///< [N m] mean over the window
    LoadParts simulated{}, closed{};
  };
  /// The 0.5 s window with the largest mean |a| (ax, ay combined).
  Window peak_window() const;
  const WeightTransfer& model() const { return wt_; }

 private:
  struct Sample {
    double t, ax, ay, vx, wheel_moment;
    LoadParts parts;
  };
  WeightTransfer wt_;
  std::vector<Sample> samples_;
};

}  // namespace apex
