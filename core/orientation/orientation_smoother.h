#pragma once
// The replay smoother: a recording is known in full, so each sample's inclination can use the
// future too. The AHRS runs forward in time and backward (the samples reversed, the rates negated);
// each run's inclination trails the truth through its accelerometer low-pass, the two in opposite
// directions, so their blend cancels that lag to first order (a zero-phase filter), and each run's
// start, where its low-pass has not yet settled, is carried by the other run.
// The heading stays the forward run's: the backward run's heading is anchored to the field where
// the recording ends, the forward one's to the field at its start, where the instrument was
// registered (the cradle) and where BROAD's reference is aligned; off that spot the field's heading
// differs by a few degrees (on BROAD's nine trials the mean residual in motion is -4 to +2 deg)
// and taking it in makes the heading worse (docs/orientation.md).
#include <vector>

#include <Eigen/Geometry>

#include "core/common/samples.h"
#include "core/orientation/ahrs.h"

namespace flexnav {

class FieldAccount;

/// Sensor to ENU for every sample of one sensor's series (time order). `field`: the forward run's
/// field account (field_account.h), as ahrsOrientations gives it.
std::vector<Eigen::Quaterniond> smoothedOrientations(const std::vector<ImuSample>& samples, const AhrsSettings& settings = {},
                                                     FieldAccount* field = nullptr);

/// Each sample's up (ENU z) in the sensor frame, from both runs: the smoother's inclination alone,
/// for a caller that keeps a heading of its own (the chain's, core/orientation/chain_orientation.h).
std::vector<Eigen::Vector3d> smoothedUps(const std::vector<ImuSample>& samples, const AhrsSettings& settings = {});

/// `q` tilted the least (in the sensor frame) so that its up is `up`: its heading kept.
Eigen::Quaterniond withInclination(const Eigen::Quaterniond& q, const Eigen::Vector3d& up);

/// The backward run's share of the blend: each run's weight grows as its low-pass settles (time
/// constant `settle_s`) over the seconds it has run clean (forward_s, backward_s); 0.5 when both
/// have, 0 (the forward run alone, as live) when neither has.
double backwardShare(double forward_s, double backward_s, double settle_s);

/// Per sample, the seconds each run has settled: the forward run since the start, or since
/// `clip_recovery_s` after the last clipped sample (ImuSample::clipped: a gyroscope at its range's
/// end integrates a wrong turn, and the run's error is then unbounded until its low-pass forgets
/// it); the backward run likewise until the end or the next clipped sample. Where one run has come
/// through a clip, the other carries the blend.
std::vector<double> forwardRunSettling_s(const std::vector<ImuSample>& samples, double clip_recovery_s);
std::vector<double> backwardRunSettling_s(const std::vector<ImuSample>& samples, double clip_recovery_s);

}  // namespace flexnav
