// The one statement of apex's frames and sign conventions (ISO 8855).
//
// World frame: right-handed, z up, gravity along -z. Built-in grounds spawn the car at the origin facing +x.
// Vehicle (body) frame: origin at the chassis centre of gravity, x forward, y left, z up.
// Wheel indices: 0 = front left (fl), 1 = front right (fr), 2 = rear left (rl), 3 = rear right (rr).
// Tire (contact patch) frame: x along the wheel heading projected on the ground, y to the left in the ground
// plane, z along the contact normal.
//
// Signs, used by every module:
//  - steer angle [rad]: positive turns the wheel's heading to the left (counter-clockwise seen from above);
//  - slip ratio [-]: (omega*R - vx) / |vx|, positive when the tire drives (patch slides backwards);
//  - slip angle [rad]: atan(vy / |vx|) of the patch velocity in the tire frame, positive when the patch slides to
//    the left; a positive slip angle produces a negative (rightward) lateral force;
//  - Fx [N] positive forward, Fy [N] positive left, Mz [N m] positive counter-clockwise seen from above,
//    all acting on the tire from the road;
//  - camber [rad]: positive when the top of the wheel leans away from the car (outward);
//  - suspension travel [m]: positive in compression (wheel moves up relative to the chassis).
#pragma once

namespace apex {

enum WheelIndex : int { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3, kNumWheels = 4 };

inline constexpr const char* kWheelSuffix[kNumWheels] = {"fl", "fr", "rl", "rr"};

inline constexpr bool is_front(int wheel) { return wheel < 2; }
inline constexpr bool is_left(int wheel) { return wheel % 2 == 0; }

}  // namespace apex
