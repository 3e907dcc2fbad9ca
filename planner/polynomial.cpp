#include "planner/polynomial.h"

namespace tiltwing {

double polyEval(const Eigen::VectorXd& c, double u) {
  double r = 0;
  for (Eigen::Index j = c.size() - 1; j >= 0; --j) r = r * u + c[j];
  return r;
}

double polyDeriv1(const Eigen::VectorXd& c, double u) {
  double r = 0;
  for (Eigen::Index j = c.size() - 1; j >= 1; --j) r = r * u + static_cast<double>(j) * c[j];
  return r;
}

double polyDeriv2(const Eigen::VectorXd& c, double u) {
  double r = 0;
  for (Eigen::Index j = c.size() - 1; j >= 2; --j) r = r * u + static_cast<double>(j * (j - 1)) * c[j];
  return r;
}

}  // namespace tiltwing
