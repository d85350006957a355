#include "core/sim/ahrs_test_cases.h"

#include <functional>
#include <string>

#include "core/common/units.h"
#include "core/sim/motion_profile.h"
#include "core/sim/sensor_disturbances.h"
#include "core/sim/sensor_rotation.h"

namespace flexnav {

namespace {

using Motion = std::function<Eigen::Quaterniond(double t_s)>;

constexpr double kStill_s = 5.0;
constexpr double kRate_hz = 100.0;
constexpr double kScoredFrom_s = 3.0;  // after the filter's start-up

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double angle_deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle_deg * kDegToRad, axis.normalized()));
}

// Generic starts: no sensor axis along a world axis.
const Eigen::Quaterniond kStartA = about({0.3, -0.5, 0.8}, 34.0);
const Eigen::Quaterniond kStartB = about({-0.7, 0.2, 0.4}, 57.0);

SensorNoise noiseWithBias(const Eigen::Vector3d& bias_dps) { return {true, bias_dps * kDegToRad}; }
const SensorNoise kNoiseA = noiseWithBias({0.3, -0.3, 0.3});
const SensorNoise kNoiseB = noiseWithBias({-0.3, 0.3, 0.3});

struct Turn {
  Eigen::Vector3d axis_world;
  double angle_deg, seconds, pause_s;
};

// Each turn a minimum-jerk move about its world axis, then still for its pause.
Motion turnsWithPauses(const std::vector<Turn>& turns, const Eigen::Quaterniond& start) {
  return [turns, start](double t) {
    Eigen::Quaterniond q = start;
    double t0 = kStill_s;
    for (const Turn& turn : turns) {
      if (t <= t0) break;
      q = about(turn.axis_world, turn.angle_deg * minimumJerk((t - t0) / turn.seconds)) * q;
      t0 += turn.seconds + turn.pause_s;
    }
    return q.normalized();
  };
}

double durationOf(const std::vector<Turn>& turns) {
  double d = kStill_s;
  for (const Turn& t : turns) d += t.seconds + t.pause_s;
  return d;
}

// `rounds` times each axis in turn, alternating the direction every round.
std::vector<Turn> roundsOfTurns(const std::vector<Eigen::Vector3d>& axes, int rounds, double angle_deg, double seconds,
                                double pause_s) {
  std::vector<Turn> turns;
  for (int r = 0; r < rounds; ++r)
    for (const Eigen::Vector3d& a : axes) turns.push_back({a, r % 2 ? -angle_deg : angle_deg, seconds, pause_s});
  return turns;
}

Motion steadyTurn(const Eigen::Vector3d& axis, double rate_dps, const Eigen::Quaterniond& start) {
  return [=](double t) { return (about(axis, t <= kStill_s ? 0.0 : rate_dps * (t - kStill_s)) * start).normalized(); };
}

Motion roll(const Eigen::Vector3d& axis, double amplitude_deg, double period_s, const Eigen::Quaterniond& start) {
  return [=](double t) {
    const double angle = t <= kStill_s ? 0.0 : amplitude_deg * std::sin(2.0 * kPi * (t - kStill_s) / period_s);
    return (about(axis, angle) * start).normalized();
  };
}

SensorRecording simulate(const Motion& motion, double duration_s, const SensorNoise& noise, std::uint64_t seed) {
  return simulateSensorMotion(motion, duration_s, kRate_hz, noise, seed);
}

AhrsTestCase scored(const std::string& name, SensorRecording r, bool for_choosing) {
  OrientationTrial t{name, std::move(r.samples), std::move(r.truth), {}};
  for (const ImuSample& s : t.samples) t.counts.push_back(s.t_s >= kScoredFrom_s);
  return {std::move(t), for_choosing};
}

const std::vector<Eigen::Vector3d> kWorldAxes = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
const std::vector<Eigen::Vector3d> kTiltedAxes = {{1.0, 1.0, 0.0}, {0.0, 1.0, 1.0}, {1.0, 0.0, -1.0}};

// Turns about every axis, so that the field check can find the magnet's offset (field_rotation_check.h).
std::vector<AhrsTestCase> attachedMagnetCases() {
  const auto turns_a = roundsOfTurns(kWorldAxes, 4, 90.0, 1.5, 4.0);
  SensorRecording a = simulate(turnsWithPauses(turns_a, kStartA), durationOf(turns_a), kNoiseA, 11);
  addAttachedMagnet(a, 20.0, {90.0, -80.0, 90.0});  // 150 uT: a 2 cm magnet a few cm away
  const auto turns_b = roundsOfTurns(kTiltedAxes, 5, 60.0, 1.0, 3.0);
  SensorRecording b = simulate(turnsWithPauses(turns_b, kStartB), durationOf(turns_b), kNoiseB, 12);
  addAttachedMagnet(b, 30.0, {-40.0, 50.0, 45.0});  // 78 uT
  return {scored("attached magnet 150 uT from 20 s, 90 deg turns about x, y, z", std::move(a), true),
          scored("attached magnet 78 uT from 30 s, 60 deg turns about tilted axes", std::move(b), false)};
}

std::vector<AhrsTestCase> passedMagnetCases() {
  SensorRecording a = simulate(roll({1.0, 0.0, 1.0}, 30.0, 20.0, kStartA), 70.0, kNoiseA, 21);
  addPassedMagnet(a, {{0.0, 0.0, 0.5}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.10, 0.02, 35.0});  // 100 uT at closest
  const auto turns_b = roundsOfTurns({Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()}, 8, 45.0, 1.0, 3.0);
  SensorRecording b = simulate(turnsWithPauses(turns_b, kStartB), durationOf(turns_b), kNoiseB, 22);
  addPassedMagnet(b, {{0.3, 0.0, 0.2}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 0.07, 0.03, 30.0});  // 210 uT
  return {scored("magnet 0.5 A m^2 passed at 10 cm, +-30 deg roll about a tilted axis", std::move(a), true),
          scored("magnet 0.36 A m^2 passed at 7 cm, 45 deg turns about z and x", std::move(b), false)};
}

std::vector<AhrsTestCase> vibrationCases() {
  SensorRecording a = simulate(roll(Eigen::Vector3d::UnitY(), 40.0, 37.0, kStartA), 60.0, kNoiseA, 31);
  addVibration(a, {10.0, 50.0, 37.0, 3.0, 0.02, Eigen::Vector3d::UnitZ()});
  const auto turns_b = roundsOfTurns({Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()}, 6, 45.0, 1.0, 5.0);
  SensorRecording b = simulate(turnsWithPauses(turns_b, kStartB), durationOf(turns_b), kNoiseB, 32);
  addVibration(b, {8.0, 1e9, 23.0, 2.0, 0.05, Eigen::Vector3d(1.0, 1.0, 0.0).normalized()});
  return {scored("vibration 3 m/s^2 at 37 Hz, +-40 deg roll about north", std::move(a), true),
          scored("vibration 2 m/s^2 at 23 Hz, 45 deg turns about x and z with pauses", std::move(b), false)};
}

std::vector<AhrsTestCase> slowTurnCases() {
  return {scored("steady 1 deg/s about north", simulate(steadyTurn(Eigen::Vector3d::UnitY(), 1.0, kStartA), 65.0, kNoiseA, 41), true),
          scored("steady 3 deg/s about (1, -1, 1)", simulate(steadyTurn({1.0, -1.0, 1.0}, 3.0, kStartB), 65.0, kNoiseB, 42),
                 false)};
}

std::vector<AhrsTestCase> fastTurnCases() {
  const auto turns_a = roundsOfTurns(kTiltedAxes, 4, 120.0, 0.8, 6.0);
  const auto turns_b = roundsOfTurns(kWorldAxes, 5, 180.0, 1.0, 2.0);
  return {scored("120 deg turns in 0.8 s about tilted axes, 6 s pauses",
                 simulate(turnsWithPauses(turns_a, kStartA), durationOf(turns_a), kNoiseA, 51), true),
          scored("180 deg turns in 1 s about x, y, z, 2 s pauses",
                 simulate(turnsWithPauses(turns_b, kStartB), durationOf(turns_b), kNoiseB, 52), false)};
}

}  // namespace

std::vector<AhrsTestCase> ahrsTestCases() {
  std::vector<AhrsTestCase> cases;
  for (const auto& kind : {attachedMagnetCases, passedMagnetCases, vibrationCases, slowTurnCases, fastTurnCases})
    for (AhrsTestCase& c : kind()) cases.push_back(std::move(c));
  return cases;
}

std::vector<OrientationTrial> ahrsTestTrials(bool for_choosing) {
  std::vector<OrientationTrial> trials;
  for (AhrsTestCase& c : ahrsTestCases())
    if (c.for_choosing == for_choosing) trials.push_back(std::move(c.trial));
  return trials;
}

}  // namespace flexnav
