#pragma once
// How far each shape can be trusted, from the chain's own signals (no truth needed):
//  - a gyroscope held at its range's end (ImuSample::clipped): the turn beyond the range is lost;
//  - each sensor's innovation: the gravity its accelerometer sees and the field its magnetometer
//    sees, turned to ENU by its own orientation, against up and against north; a correct
//    orientation leaves only the accelerations of motion and noise there, a wrong one its error;
//  - live, a loop forming (core/shape/forming_loop.h): the lumen ahead of it moves, and the
//    path memory still holds it where it was;
//  - the start: no cradle reference where one was planned, or a cradle whose accelerometers do
//    not read g (the calibration is missing or wrong).
// Each sensor's tangent error is taken as the innovation beyond what motion explains; the
// shape's position error follows as shapeUncertainty_mm does for a constant one (a random walk).
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/samples.h"

namespace flexnav {

/// Why a shape is doubted: a bit set.
enum ShapeDoubt : unsigned {
  kDoubtGyroClipped = 1u << 0,
  kDoubtOrientationOff = 1u << 1,
  kDoubtNoCradle = 1u << 2,  // a cradle was planned, but the instrument moved from the start
  kDoubtUncalibrated = 1u << 3,
  kDoubtNotAssessed = 1u << 4,  // a method without an error estimate of its own (the paper's)
  kDoubtLoopForming = 1u << 5,  // live: a loop forming moves the lumen the path memory holds
};

/// One phrase per doubt, joined by `separator` ("" for none).
std::string describeDoubts(unsigned doubts, const std::string& separator = ", ");

struct ShapeQuality {
  bool trusted = true;
  double tip_error_mm = 0.0;  // the estimated 1-sigma position error at the tip
  unsigned doubts = 0;        // ShapeDoubt bits
};

struct ChainHealthSettings {
  // The innovations are low-passed over about one push of the scope, so that a pull's and a
  // push's accelerations cancel while an orientation error (held until the AHRS corrects it over
  // its 3 s and 15 s) stays.
  double innovation_tau_s = 1.0;
  // What a right orientation shows: a scope's sustained accelerations stay under 0.17 m/s^2
  // (1 deg of tilt) in the simulator's insertions and in colonoscopy (tip speeds of 10-50 mm/s).
  double allowance_deg = 1.0;
  // A sensor tilted this far off its gravity marks the shape as doubted. Its heading's innovation
  // only adds to its sigma: a field bent by steel nearby looks the same as a heading error.
  double doubt_deg = 3.0;
  // A sensor whose field magnitude is this far from the chain's median is near steel or a magnet:
  // its heading's innovation is not used (calibrated magnetometers agree to 0.2 %).
  double field_tolerance = 0.05;
  double clip_hold_s = 2.0;     // a clipped gyro is doubted this long after its last clip, at least
  // A calibrated accelerometer at rest reads g to 0.1 % (docs/calibration.md); an uncalibrated
  // ICM-20948 is off by up to 0.5 % in sensitivity and 25 mg in offset.
  double cradle_g_tolerance = 0.01;
  double trusted_tip_error_mm = 5.0;  // above it a shape is not trusted
};

class ChainHealth {
 public:
  explicit ChainHealth(size_t sensors, const ChainHealthSettings& settings = {});

  /// One calibrated sample per sensor (instrument order), each sensor's orientation (sensor to
  /// ENU, from its AHRS), which sensors' fields the chain rejects (a magnet near), the period.
  void update(const std::vector<const ImuSample*>& samples, const std::vector<Eigen::Quaterniond>& sensor_to_enu,
              const std::vector<bool>& field_rejected, double period_s);
  /// At the cradle reference. `as_planned` false: a cradle was planned but the instrument moved
  /// from the start (the AHRS's own orientations are used, their heading not referenced);
  /// `rested`: the still start was used (its accelerometers are checked against g).
  void startFrom(bool as_planned, bool rested);

  /// Each sensor's tangent error (rad, 1-sigma): `floor_rad` plus its innovation beyond the allowance.
  std::vector<double> sensorSigmas_rad(double floor_rad) const;
  unsigned doubts() const;
  double innovation_deg(size_t sensor) const;  // tilt and heading
  double tilt_deg(size_t sensor) const;

  const ChainHealthSettings& settings() const { return settings_; }

 private:
  struct Sensor {
    Eigen::Vector3d up_lp = Eigen::Vector3d::UnitZ();  // the accelerometer's direction, ENU, low-passed
    Eigen::Vector2d north_lp = Eigen::Vector2d::UnitY();  // the field's horizontal direction, ENU, low-passed
    double since_clip_s = 1e9;
    bool started = false;
  };
  void updateSensor(Sensor& sensor, const ImuSample& sample, const Eigen::Quaterniond& sensor_to_enu,
                    bool field_used, double gain, double period_s);

  ChainHealthSettings settings_;
  std::vector<Sensor> sensors_;
  double rest_g_sum_ = 0.0;  // the accelerometers' magnitude over the still start, summed
  long rest_g_count_ = 0;
  unsigned start_doubts_ = 0;
  bool started_ = false;
};

/// For shapes of a method that cannot assess itself: untrusted, error unknown (NaN).
ShapeQuality unassessedQuality();

/// A shape's quality from the chain's doubts then and its estimated error at the tip.
ShapeQuality assessShape(const ChainHealthSettings& settings, unsigned doubts, double tip_error_mm);

}  // namespace flexnav
