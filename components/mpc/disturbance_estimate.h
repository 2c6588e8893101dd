#pragma once

// How much of the vehicle's motion the plan model does not explain: the
// running root-mean-square of the vertical acceleration left over when the
// step's measured change of velocity is compared with what the plan model
// predicts for the command sent (thrust noise, gusts, a kick, sensor
// noise; the model's own error is far below them). The MPC keeps its
// descent envelope, a margin for exactly these, in proportion to it, so a
// vehicle that meets none brakes late and hard, near the propellant optimum.

namespace hydestoc {

class DisturbanceEstimate {
 public:
  /// `time_constant_s`: how long a disturbance is remembered (an
  /// exponentially weighted mean of the squares over about that long).
  DisturbanceEstimate(double time_constant_s, double step_s);
  void reset() { mean_square_ = 0.0; }
  /// One step's unexplained vertical acceleration, m/s^2.
  void observe(double residual_mps2);
  double rms_mps2() const;

 private:
  double weight_;  ///< of the newest square in the running mean
  double mean_square_ = 0.0;
};

}  // namespace hydestoc
