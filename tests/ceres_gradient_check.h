#pragma once
// The shared check every Ceres cost in FlexNav goes through: its Jacobians (automatic or
// analytic) against numeric differences, with Ceres' own GradientChecker.
#include <gtest/gtest.h>

#include <vector>

#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>

namespace flexnav::testing {

inline void expectJacobiansMatchNumeric(const ceres::CostFunction& cost, std::vector<double*> parameters,
                                        double relative_precision = 1e-6) {
  ceres::NumericDiffOptions numeric;
  numeric.relative_step_size = 1e-6;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  const ceres::GradientChecker checker(&cost, no_manifolds, numeric);
  ceres::GradientChecker::ProbeResults results;
  const bool ok = checker.Probe(parameters.data(), relative_precision, &results);
  EXPECT_TRUE(ok) << results.error_log;
  EXPECT_LT(results.maximum_relative_error, relative_precision);
}

}  // namespace flexnav::testing
