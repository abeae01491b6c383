#pragma once
// Standard gravity, the one value the planner, the simulated IMU and the mg conversion share
// (an IMU's 1 mg is 1/1000 of it by definition).

namespace spoonbot {

inline constexpr double kGravityMS2 = 9.80665; //!< [m/s^2] standard gravity

} // namespace spoonbot
