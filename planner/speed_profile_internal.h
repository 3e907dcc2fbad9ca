// Internal to the P1 backends (speed_profile*.cpp) and their tests; not part of the public API.
// Holds the preprocessed problem data shared by the LP, cutting-plane and IPOPT backends.
#pragma once

#include <string>
#include <vector>

#include "planner/aircraft_params.h"
#include "planner/speed_profile.h"

namespace tiltwing {
namespace p1 {

/// P1-dagger in the form every backend builds from. Variables x = [tau_0..tau_{N-1}, E_0..E_N].
/// Rows 0..N-1: dynamics  E_{k+1} - E_k + h_k (c_k E_k - tau_k) = -h_k d_k,  h_k = 2 delta_k / m
/// Rows N..2N-1: accel.   E_{k+1} - E_k in [2 delta_k a_lo, 2 delta_k a_hi]
/// Both rows are in E units [m^2/s^2], the paper's form: in newtons (times m/2delta_k) the rounding
/// floor of the row values reaches 1e-9 at N = 8000 and IPOPT cannot meet tol = 1e-9.
struct Data {
  int n = 0;                    // N, number of steps
  double mass = 0;              // m [kg]
  std::vector<double> accel_lo, accel_hi;  // (N) a_lo, a_hi per step [m/s^2]
  double power_max = 0;         // P_bar [W]
  double e_max = 0;             // V_bar^2 [m^2/s^2]
  double time_weight = 0;       // w_t [1/s]
  double obj_scale = 1;         // backends minimise obj_scale * objective (tau coefficients <= 1)
  std::vector<double> delta;    // (N) step lengths [m]
  std::vector<double> c, d;     // (N) energyCoefficient and gravityTerm per step
  std::vector<double> h;        // (N) h_k = 2 delta_k / m, the coefficient of the forces [m/kg]
  std::vector<double> tau_lo, tau_hi;  // (N) bounds of tau_k; equal where tau_k is fixed [N]
  std::vector<double> e_lo, e_hi;      // (N+1) bounds of E_k; E_0, E_N fixed [m^2/s^2]

  int tauIndex(int k) const { return k; }      ///< column of tau_k
  int energyIndex(int k) const { return n + k; }  ///< column of E_k
  int numVars() const { return 2 * n + 1; }     ///< number of columns
  int numRows() const { return 2 * n; }         ///< number of rows
};

/// Builds Data from validated inputs (call inputError first).
Data buildData(const AircraftParams& p, const SpeedProfileProblem& prob, const SpeedProfileSettings& s);

/// Malformed input (sizes, NaN, non-positive steps, nonsensical settings); empty if none.
std::string inputError(const AircraftParams& p, const SpeedProfileProblem& prob, const SpeedProfileSettings& s);

/// Physically impossible data found by the cheap checks of speedProfilePrecheck; empty if none.
std::string physicalError(const AircraftParams& p, const SpeedProfileProblem& prob, const SpeedProfileSettings& s);

/// Exact feasibility test by forward interval propagation of the reachable E_k, O(N).
/// Returns "" if P1 is feasible, else a diagnosis naming the binding limit and the step k.
std::string reachabilityDiagnosis(const Data& data);

/// Constant-acceleration start E_k (linear in s between e0 and ef, inside the bounds), tau_k from the
/// dynamics, clipped to its bounds. x0 (2N+1).
void startingPoint(const Data& data, std::vector<double>* x0);

/// The most violated constraint of r's iterate, with its step k and position s; "" without an iterate.
std::string worstViolation(const Data& data, const SpeedProfileResult& r);

/// Fills energy/tau from x (2N+1) and the objective, energy_term and time of r.
void fillResult(const Data& data, const std::vector<double>& x, SpeedProfileResult* r);

/// Backends. Each sets status, iterations, solver, message and (when it has one) the iterate.
void solveClp(const Data& data, const SpeedProfileSettings& s, SpeedProfileResult* r);
void solveGlpk(const Data& data, const SpeedProfileSettings& s, SpeedProfileResult* r);
void solveIpopt(const Data& data, const SpeedProfileSettings& s, SpeedProfileResult* r);
void solveCuttingPlane(const Data& data, const SpeedProfileSettings& s, SpeedProfileResult* r);
void solveStructured(const Data& data, const SpeedProfileSettings& s, SpeedProfileResult* r);

/// Column-major sparse form of the 2N rows above, shared by CLP and GLPK.
struct LpMatrix {
  std::vector<int> start;       // (2N+2) column starts
  std::vector<int> row;         // (5N) row indices
  std::vector<double> value;    // (5N) coefficients
  std::vector<double> row_lo, row_hi;  // (2N) row bounds
};
/// Assembles the constraint matrix and row bounds of Data.
void buildLpMatrix(const Data& data, LpMatrix* lp);

}  // namespace p1
}  // namespace tiltwing
