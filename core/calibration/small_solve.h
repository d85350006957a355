#pragma once
// A small calibration problem (a few parameters, dense) solved quietly by Ceres.
#include <ceres/ceres.h>

namespace flexnav {

inline bool solvedSmallProblem(ceres::Problem& problem, int max_iterations = 50) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  options.max_num_iterations = max_iterations;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return summary.termination_type == ceres::CONVERGENCE;
}

}  // namespace flexnav
