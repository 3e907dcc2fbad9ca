// Dense univariate polynomials in ascending coefficients, with a fixed affine argument scaling.
#pragma once

#include <Eigen/Dense>

namespace tiltwing {

/// Evaluates sum c_j u^j (Horner).
double polyEval(const Eigen::VectorXd& c, double u);
/// First derivative with respect to u.
double polyDeriv1(const Eigen::VectorXd& c, double u);
/// Second derivative with respect to u.
double polyDeriv2(const Eigen::VectorXd& c, double u);

}  // namespace tiltwing
