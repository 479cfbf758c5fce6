// The Pacejka '89 magic formula exactly as in docs/tires.md, in its native units.
// This is the raw formula: no friction scale, no mirroring, no sign convention change. tire.h builds the vehicle
// tire on top of it.
#pragma once
#include "vehicle/tire_params.h"

namespace apex::pacejka89 {

/// Longitudinal force [N]. fz_kN: vertical load [kN]; slip_percent: slip ratio [%].
double fx(const Pacejka89Coefficients& p, double fz_kN, double slip_percent);
/// Lateral force [N]. slip_deg: slip angle [deg] (raw formula: Fy > 0 for alpha > 0); camber_deg [deg].
double fy(const Pacejka89Coefficients& p, double fz_kN, double slip_deg, double camber_deg);
/// The vertical shift Sv of fy [N] (camber thrust and conicity): the part of fy that is not bounded by D.
double fy_vertical_shift(const Pacejka89Coefficients& p, double fz_kN, double camber_deg);
/// Aligning moment [N m]. Same inputs as fy.
double mz(const Pacejka89Coefficients& p, double fz_kN, double slip_deg, double camber_deg);

/// Slip at which |fx| peaks [%] and slip angle at which fy peaks [deg] (found numerically on the formula, used by
/// the combined-slip model to normalise slips). Both are positive.
double peak_slip_percent(const Pacejka89Coefficients& p, double fz_kN);
double peak_slip_deg(const Pacejka89Coefficients& p, double fz_kN, double camber_deg);

}  // namespace apex::pacejka89
