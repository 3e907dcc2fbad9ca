// DC decomposition of the normal-force function f_k(alpha) = g_k - h_k (paper, Sec. III-D):
// least-squares polynomial fit, the trace-minimising SDP in closed form, recovery of g and h,
// and the lookup table over (E, tau) with bilinear interpolation.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "planner/aircraft_params.h"

namespace tiltwing {

/// Settings of the DC step (scenario section `dc`).
struct DcSettings {
  int degree = 12;                    // 2n: degree of the fit of f_k (paper 26; docs/paper-notes.md: 12 limits curvature inflation)
  double alpha_lo = -30 * M_PI / 180; // fit range of alpha [rad]; must avoid the poles of T(tau, alpha)
  double alpha_hi = 80 * M_PI / 180;
  int fit_samples = 241;              // samples of f on the fit range
  int grid_speed = 32;                // lookup table nodes in V (or E)
  int grid_tau = 32;                  // lookup table nodes in tau
  enum class Weights { Speed, Energy };
  Weights weights = Weights::Speed;   // bilinear weights linear in V = sqrt(E) (docs/paper-notes.md) or in E (paper)
  enum class Mode { Table, PerStep };
  Mode mode = Mode::Table;            // Table: paper's lookup; PerStep: split at each (E_k, tau_k) (improvement)
  int threads = 0;                    // threads that build the table (0: one per core, at most 8); the nodes are
                                      // independent, so the table is the same for any number
};

/// A DC pair on the fit range, in the scaled argument u = (alpha - centre)/half_width.
struct DcPair {
  Eigen::VectorXd g, h;  // ascending coefficients in u, same length
};

/// Result of one split with its diagnostics.
struct DcSplitResult {
  DcPair pair;
  Eigen::VectorXd f;          // fitted polynomial of f (ascending in u, degree 2n)
  double fit_rms = 0, fit_max = 0;  // fit error against the samples [N]
  double inflation = 0;       // max|g''| / max|f''| on the range
  double min_g2 = 0, min_h2 = 0;    // smallest g'', h'' on the range (>= 0 when convex) [N/rad^2]
};

/// The Gram matrix (28) of a polynomial of degree 2n: entry (i,j) = p_{i+j} / #{pairs with sum i+j}.
Eigen::MatrixXd gramMatrix(const Eigen::VectorXd& p);
/// Gram matrix of the second derivative, H = D'^2 P + P D^2 + 2 D' P D (paper, Sec. III-D).
Eigen::MatrixXd hessianGram(const Eigen::MatrixXd& gram);
/// Closed-form optimum of  min tr X  s.t.  X >= 0, X - A >= 0 : the positive part of A.
Eigen::MatrixXd sdpPositivePart(const Eigen::MatrixXd& a);
/// Coefficients of y' H y, with y = [1 u ... u^n].
Eigen::VectorXd gramToPoly(const Eigen::MatrixXd& h);
/// Twice-integrated polynomial (zero value and slope at u = 0).
Eigen::VectorXd integrateTwice(const Eigen::VectorXd& c);
/// DC split of a fitted polynomial f: g'' = y' (H_f)_+ y, h = g - f.
DcPair dcSplitPolynomial(const Eigen::VectorXd& f);

/// The DC machinery on a fixed fit range: fitting, splitting, the lookup table and per-step models.
class DcDecomposition {
 public:
  /// Prepares the fit basis; throws std::invalid_argument if the range reaches a pole of T(tau, alpha).
  DcDecomposition(const AircraftParams& p, const DcSettings& s);

  /// Fits f(., E, tau) and splits it.
  DcSplitResult split(double energy, double tau) const;

  /// Builds the lookup table over V in [v_lo, v_hi] and tau in [0, tau_hi].
  void buildTable(double v_lo, double v_hi, double tau_hi);

  /// DC pair at (E, tau): bilinear interpolation of the table, or a direct split in PerStep mode.
  DcPair at(double energy, double tau) const;

  /// Scaled argument u of alpha, and the chain factor d u / d alpha.
  double toU(double alpha) const { return (alpha - centre_) / half_; }
  double dudAlpha() const { return 1.0 / half_; }
  double alphaLo() const { return s_.alpha_lo; }
  double alphaHi() const { return s_.alpha_hi; }

  /// Table diagnostics: worst fit error, worst inflation and the smallest second derivatives.
  struct TableReport {
    int nodes = 0;
    double fit_max = 0, fit_rms_max = 0, inflation_max = 0, min_g2 = 0, min_h2 = 0;
    bool convex = true;
    /// Takes one split's diagnostics into the report (the table's nodes, or per-step splits).
    void add(const DcSplitResult& r);
  };
  const TableReport& report() const { return report_; }
  const DcSettings& settings() const { return s_; }

 private:
  AircraftParams p_;
  DcSettings s_;
  double centre_ = 0, half_ = 1;
  Eigen::VectorXd sample_u_;    // (fit_samples) scaled sample positions
  Eigen::MatrixXd fit_;         // (2n+1 x fit_samples) least-squares operator
  std::vector<double> grid_x_;  // table nodes in V or E
  std::vector<double> grid_tau_;
  std::vector<DcPair> table_;   // grid_speed x grid_tau, row-major in the speed index
  TableReport report_;
};

/// Local quadratic model q(a) = c0 + c1 (a - a0) + c2 (a - a0)^2 of g or h, in alpha [rad].
struct Quadratic {
  double a0 = 0, c0 = 0, c1 = 0, c2 = 0;
  double value(double a) const { const double d = a - a0; return c0 + d * (c1 + d * c2); }
  double slope(double a) const { return c1 + 2 * c2 * (a - a0); }
};

/// Least-squares quadratic fit of the DC pair's g and h on [a0 - w, a0 + w] (paper, remark v).
/// c2 is clipped at zero so both refits stay convex.
void quadraticRefit(const DcDecomposition& dc, const DcPair& pair, double a0, double half_width,
                    Quadratic* g, Quadratic* h);

}  // namespace tiltwing
